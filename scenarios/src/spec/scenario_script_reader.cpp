// Reading a scenario file's pipeline keys, stability experiment and script
// (scenarios/scenario_spec.hpp), and echoing a spec as JSON.
#include <map>
#include <sstream>
#include <vector>

#include "common/option_table.hpp"
#include "recognition/coder.hpp"
#include "spec/scenario_spec_reader.hpp"

namespace icub::scenarios {

using namespace yaml;

namespace {

// The keys scenario files used before the pipeline options had one dotted name each; they keep
// working (docs/scenarios.md lists them).
const std::map<std::string, std::string>& pipeline_key_aliases() {
  static const std::map<std::string, std::string> aliases{
      {"coder", "coder.type"},
      {"neighbours", "coder.neighbours"},
      {"sc_lambda", "coder.lambda"},
      {"pooling", "pooling.type"},
      {"levels", "pooling.levels"},
      {"mwl_clusters", "pooling.mwl_clusters"},
      {"mlcw_level", "pooling.mlcw_level"},
      {"mlcw_folds", "pooling.mlcw_folds"},
      {"dictionary_size", "dictionary.size"},
      {"dictionary_samples", "dictionary.max_samples"},
      {"dictionary_iterations", "dictionary.max_iterations"},
      {"classifier", "classifier.type"},
      {"c", "classifier.c"},
      {"rls_lambda", "classifier.lambda"},
      {"weighted", "classifier.weighted"},
      {"step", "sift.step"},
      {"patch", "sift.patch_sizes"},  // one patch side, not a list
      {"power", "normalization.power"},
  };
  return aliases;
}

}  // namespace

void read_pipeline(const YAML::Node& node, const YamlContext& context, ScenarioSpec& spec) {
  recognition::PipelineOptions& p = spec.pipeline;
  // The twin's crops are small and the runs short: smaller defaults than the paper's K = 1024.
  p.dictionary.size = 128;
  p.dictionary.max_samples = 50'000;
  p.dictionary.max_iterations = 30;
  p.classifier.type = recognition::ClassifierType::rls;  // learning on the fly is one update
  p.threads = 1;  // deterministic timing; the machine is shared
  if (!node.IsMap()) context.fail(node, "pipeline", "expected a mapping (key: value ...)");
  const auto& table = recognition::PipelineOptions::table();
  std::map<std::string, YAML::Node> value_of;  // dotted name → the value that set it
  std::map<std::string, std::string> key_of;   // dotted name → the key it was written as
  for (const auto& entry : node) {
    const std::string key = key_text(entry.first, "pipeline.?", context);
    const std::string where = "pipeline." + key;
    const auto alias = pipeline_key_aliases().find(key);
    const std::string name = alias == pipeline_key_aliases().end() ? key : alias->second;
    const auto* field = table.find(name);
    if (field == nullptr) context.fail(entry.first, where, "unknown key (typo?)");
    if (name.ends_with(".seed"))
      context.fail(entry.first, where, "derived from the scenario's seed (set seed: instead)");
    if (key_of.contains(name))
      context.fail(entry.first, where,
                   "sets " + name + " again (already set as " + key_of[name] + ")");
    if (key == "patch")
      p.sift.patch_sizes = {as_int(entry.second, where, context)};
    else
      field->from_yaml(p, entry.second, where, context);
    value_of[name] = entry.second;
    key_of[name] = key;
    spec.pipeline_keys[key] = field->to_json(p);
  }
  set_seed(spec, spec.seed);
  try {
    p.check();
  } catch (const Error& e) {
    const std::string name = e.field().value_or("");
    const auto found = value_of.find(name);
    context.fail(found == value_of.end() ? node : found->second, "pipeline." + name, e.message());
  }
}

void set_seed(ScenarioSpec& spec, std::uint64_t seed) {
  spec.seed = seed;
  spec.pipeline.dictionary.seed = seed + 1;
  spec.pipeline.pooling.seed = seed + 1;
  spec.pipeline.classifier.seed = seed + 1;
}

void read_stability(const YAML::Node& node, const YamlContext& context, ScenarioSpec& spec) {
  StabilityExperiment& s = spec.stability;
  MapReader map(node, "stability", context);
  if (auto n = map.take("coders"); n) {
    const std::vector<std::string> names = as_strings(n, map.field("coders"), context);
    if (names.empty()) context.fail(n, map.field("coders"), "needs at least one coder");
    s.coders.clear();
    for (size_t i = 0; i < names.size(); ++i) {
      try {
        s.coders.push_back(recognition::parse_coder_type(names[i]));
      } catch (const Error& e) {
        context.fail(n[i], map.field("coders") + "[" + std::to_string(i) + "]", e.message());
      }
    }
  }
  if (auto n = map.take("shift"); n) {
    s.shift = as_int(n, map.field("shift"), context);
    if (s.shift < 1 || s.shift > 16) context.fail(n, map.field("shift"), "must lie in [1, 16] px");
  }
  if (auto n = map.take("objects"); n) {
    s.objects = as_strings(n, map.field("objects"), context);
    for (size_t i = 0; i < s.objects.size(); ++i) {
      check_catalogue_object(s.objects[i], n[i],
                             map.field("objects") + "[" + std::to_string(i) + "]", context);
    }
  }
  if (auto n = map.take("seconds"); n) {
    s.seconds = as_number(n, map.field("seconds"), context);
    if (!(s.seconds > 0 && s.seconds <= 600)) {
      context.fail(n, map.field("seconds"), "must lie in (0, 600] s");
    }
  }
  if (auto n = map.take("frame_stride"); n) {
    s.frame_stride = as_int(n, map.field("frame_stride"), context);
    if (s.frame_stride < 1 || s.frame_stride > 100) {
      context.fail(n, map.field("frame_stride"), "must lie in [1, 100]");
    }
  }
  map.finish();
}

namespace {

bool is_action(CommandKind kind) {
  return kind == CommandKind::point || kind == CommandKind::touch || kind == CommandKind::push ||
         kind == CommandKind::grasp;
}

// The catalogue object shown for `label` (human and robot modes), from world.objects.
std::string object_for(const std::string& label, const ScenarioSpec& spec, const YAML::Node& node,
                       const std::string& field, const YamlContext& context) {
  const auto found = spec.world.objects.find(label);
  if (found == spec.world.objects.end()) {
    context.fail(node, field,
                 "no object for label '" + label + "': add 'object:' or world.objects." + label);
  }
  return found->second;
}

double read_seconds(MapReader* map, double fallback, const YamlContext& context) {
  if (map == nullptr) return fallback;
  const auto n = map->take("seconds");
  if (!n) return fallback;
  const double seconds = as_number(n, map->field("seconds"), context);
  if (!(seconds > 0 && seconds <= 600)) {
    context.fail(n, map->field("seconds"), "must lie in (0, 600] s");
  }
  return seconds;
}

// The seconds of `wait <seconds>`; 0 (refused by the caller) when the word is not a number.
double seconds_of(const std::string& word) {
  std::istringstream in(word);
  double seconds = 0;
  std::string rest;
  if (!(in >> seconds) || (in >> rest)) return 0;
  return seconds;
}

// `place <object> at <x> <y>` / `place: {object: o, x: 0.3, y: 0.1}`, `remove <object>`.
void read_table_edit(ScenarioCommand& command, MapReader* map,
                     const std::vector<std::string>& place_at, const YAML::Node& item,
                     const std::string& where, const YamlContext& context) {
  const bool place = command.kind == CommandKind::place;
  if (map) {
    if (!command.label.empty()) context.fail(item, where + ".label", "use object: <scene object>");
    const auto n = map->take("object");
    if (n) command.object = as_string(n, map->field("object"), context);
    for (const char* axis : {"x", "y"}) {
      if (!place) break;
      const auto v = map->take(axis);
      if (!v) context.fail(item, where, std::string("needs ") + axis + " (m, world frame)");
      (axis[0] == 'x' ? command.x : command.y) = as_number(v, map->field(axis), context);
    }
  } else {
    command.object = command.label;
    std::vector<std::string> words = place_at;
    if (!words.empty() && words.front() == "at") words.erase(words.begin());
    if (place) {
      std::istringstream in(words.size() == 2 ? words[0] + " " + words[1] : "");
      std::string rest;
      if (!(in >> command.x >> command.y) || (in >> rest)) {
        context.fail(item, where, "expected 'place <object> at <x> <y>' (world metres)");
      }
    }
  }
  command.label = "";
  if (command.object.empty()) context.fail(item, where, "missing the scene object");
}

ScenarioCommand read_command(const YAML::Node& item, const std::string& field,
                             const YamlContext& context, const ScenarioSpec& spec) {
  ScenarioCommand command;
  command.line = item.Mark().line + 1;
  std::string word;
  YAML::Node body;  // the mapping of the long form (has_body), unused in the short forms
  bool has_body = false;
  std::string argument;
  std::vector<std::string> place_at;  // the short form's `at x y` (place)
  if (item.IsScalar()) {
    std::istringstream words(item.Scalar());
    words >> word >> argument;
    for (std::string extra; words >> extra;) place_at.push_back(extra);
    if (!place_at.empty() && word != "place")
      context.fail(item, field, "expected '<command> <label>', got '" + item.Scalar() + "'");
  } else if (item.IsMap() && item.size() == 1) {
    word = key_text(item.begin()->first, field, context);
    const YAML::Node value = item.begin()->second;
    if (value.IsMap()) {
      body = value;
      has_body = true;
    } else {
      argument = as_string(value, field + "." + word, context);
    }
  } else {
    context.fail(item, field, "expected '<command> <label>' or '<command>: {key: value ...}'");
  }
  try {
    command.kind = kCommandKindNames.parse(word);
  } catch (const Error& e) {
    context.fail(item, field, e.message());
  }
  const std::string where = field + "." + word;
  std::optional<MapReader> map;
  if (has_body) map.emplace(body, where, context);
  auto take_string = [&](const char* key) -> std::string {
    if (!map) return "";
    const auto n = map->take(key);
    return n ? as_string(n, map->field(key), context) : "";
  };
  command.label = map ? take_string("label") : argument;

  const bool exploration = spec.mode == ScenarioMode::human || spec.mode == ScenarioMode::robot;
  const bool tabletop = spec.mode == ScenarioMode::tabletop;
  const bool table_edit = command.kind == CommandKind::place ||
                          command.kind == CommandKind::remove || command.kind == CommandKind::wait;
  if (spec.mode == ScenarioMode::stability) {
    context.fail(item, field, "the stability mode has no script (use the stability: section)");
  }
  if ((command.kind == CommandKind::train && !exploration) ||
      ((command.kind == CommandKind::name || command.kind == CommandKind::where ||
        is_action(command.kind) || table_edit) &&
       !tabletop)) {
    context.fail(item, where,
                 "'" + word + "' is not a command of the " + to_string(spec.mode) + " mode");
  }
  switch (command.kind) {
    case CommandKind::train:
      command.object = take_string("object");
      if (command.object.empty())
        command.object = object_for(command.label, spec, item, where, context);
      else
        check_catalogue_object(command.object, body["object"], where + ".object", context);
      command.seconds = read_seconds(map ? &*map : nullptr, spec.train_seconds, context);
      break;
    case CommandKind::what:
      command.object = take_string("object");
      command.expect = take_string("expect");
      if (command.expect.empty()) command.expect = command.label;
      if (exploration) {
        if (command.object.empty()) {
          if (command.label.empty())
            context.fail(item, where, "needs a label or an object to show");
          command.object = object_for(command.label, spec, item, where, context);
        } else {
          check_catalogue_object(command.object, body["object"], where + ".object", context);
        }
        command.seconds = read_seconds(map ? &*map : nullptr, spec.what_seconds, context);
      } else if (command.object.empty() && command.label.empty()) {
        context.fail(item, where, "needs the label of a named object, or object: <scene object>");
      }
      break;
    case CommandKind::name:
      command.object = take_string("object");
      if (command.object.empty()) command.object = command.label;
      break;
    case CommandKind::place:
    case CommandKind::remove:
      read_table_edit(command, map ? &*map : nullptr, place_at, item, where, context);
      break;
    case CommandKind::wait:
      command.seconds = map ? read_seconds(&*map, 0, context) : seconds_of(argument);
      if (!(command.seconds > 0 && command.seconds <= 600))
        context.fail(item, where, "needs the seconds to wait, in (0, 600]");
      command.label = "";
      break;
    default:
      break;
  }
  if (map && ((tabletop && (command.kind == CommandKind::what ||
                            command.kind == CommandKind::where || is_action(command.kind))) ||
              (exploration && command.kind == CommandKind::what))) {
    if (auto n = map->take("outcome"); n)
      command.outcome = as_string(n, map->field("outcome"), context);
  }
  if (map && (command.kind == CommandKind::train || command.kind == CommandKind::what)) {
    if (auto n = map->take("day"); n) {
      command.day = as_int(n, map->field("day"), context);
      if (*command.day != 1 && *command.day != 2) {
        context.fail(n, map->field("day"), "must be 1 (world.day) or 2 (world.test_day)");
      }
      if (*command.day == 2 && !spec.world.test_day) {
        context.fail(n, map->field("day"), "day 2 needs world.test_day");
      }
    }
  }
  if (map) map->finish();
  if (command.label.empty() && command.kind != CommandKind::what && !table_edit) {
    context.fail(item, where, "missing the label");
  }
  return command;
}

}  // namespace

ScenarioCommand parse_script_command(const std::string& text, const ScenarioSpec& spec,
                                     const std::string& source_name) {
  const YamlContext context{source_name};
  YAML::Node item;
  try {
    item = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error("not a command: " + e.msg).file(source_name);
  }
  if (!item.IsDefined() || item.IsNull()) throw Error("empty command").file(source_name);
  return read_command(item, "command", context, spec);
}

void read_script(const YAML::Node& node, const YamlContext& context, ScenarioSpec& spec) {
  if (!node.IsSequence()) context.fail(node, "script", "expected a list of commands");
  for (size_t i = 0; i < node.size(); ++i) {
    spec.script.push_back(
        read_command(node[i], "script[" + std::to_string(i) + "]", context, spec));
  }
}

nlohmann::json to_json(const ScenarioSpec& spec) {
  nlohmann::json script = nlohmann::json::array();
  for (const auto& c : spec.script) {
    nlohmann::json command = {{"command", to_string(c.kind)}, {"line", c.line}};
    if (!c.label.empty()) command["label"] = c.label;
    if (!c.object.empty()) command["object"] = c.object;
    if (!c.expect.empty()) command["expect"] = c.expect;
    if (c.seconds > 0) command["seconds"] = c.seconds;
    if (c.day) command["day"] = *c.day;
    if (c.kind == CommandKind::place) command["at"] = {c.x, c.y};
    if (c.outcome) command["outcome"] = *c.outcome;
    script.push_back(command);
  }
  nlohmann::json criteria = nlohmann::json::array();
  for (const auto& c : spec.criteria) {
    criteria.push_back(
        {{"metric", c.metric}, {"op", c.op}, {"value", c.value}, {"units", c.units}});
  }
  nlohmann::json world = {{"scene", spec.world.scene},
                          {"day", {{"index", spec.world.day.index}, {"seed", spec.world.day.seed}}},
                          {"frame_rate", spec.world.frame_rate},
                          {"table_objects", spec.world.table_objects},
                          {"grasp_weld", spec.world.grasp_weld},
                          {"objects", spec.world.objects}};
  if (spec.world.test_day) {
    world["test_day"] = {{"index", spec.world.test_day->index},
                         {"seed", spec.world.test_day->seed}};
  }
  nlohmann::json json = {
      {"name", spec.name},
      {"file", spec.source_file},
      {"mode", to_string(spec.mode)},
      {"seed", spec.seed},
      {"realtime", spec.realtime},
      {"world", world},
      {"pipeline", recognition::to_json(spec.pipeline)},
      {"recognizer", !spec.recognizer.plugin.empty()
                         ? nlohmann::json{{"plugin", spec.recognizer.plugin}}
                     : spec.recognizer.command.empty()
                         ? nlohmann::json("built-in")
                         : nlohmann::json{{"command", spec.recognizer.command},
                                          {"timeout_ms", spec.recognizer.timeout_ms}}},
      {"voting", {{"buffer", spec.voting.buffer}, {"share", spec.voting.share}}},
      {"script", script},
      {"criteria", criteria}};
  if (spec.mode == ScenarioMode::stability) {
    std::vector<std::string> coders;
    for (const auto type : spec.stability.coders) coders.push_back(recognition::to_string(type));
    json["stability"] = {{"coders", coders},
                         {"shift", spec.stability.shift},
                         {"objects", spec.stability.objects},
                         {"seconds", spec.stability.seconds},
                         {"frame_stride", spec.stability.frame_stride}};
  }
  return json;
}

}  // namespace icub::scenarios
