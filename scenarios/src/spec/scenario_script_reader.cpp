// Reading a scenario file's pipeline keys, stability experiment and script
// (scenarios/scenario_spec.hpp), and echoing a spec as JSON.
#include <sstream>

#include "recognition/coder.hpp"
#include "spec/scenario_spec_reader.hpp"

namespace icub::scenarios {

using namespace yaml;

std::string to_string(CommandKind kind) {
  switch (kind) {
    case CommandKind::train:
      return "train";
    case CommandKind::forget:
      return "forget";
    case CommandKind::what:
      return "what";
    case CommandKind::name:
      return "name";
    case CommandKind::where:
      return "where";
    case CommandKind::point:
      return "point";
    case CommandKind::touch:
      return "touch";
    case CommandKind::push:
      return "push";
    case CommandKind::grasp:
      return "grasp";
  }
  return "?";
}

namespace {

// "bce-ann" is BCE with the approximate (kd-forest) search.
void set_coder(const std::string& name, recognition::CoderOptions& coder, const YAML::Node& node,
               const std::string& field, const YamlContext& context) {
  if (name == "bce-ann") {
    coder.type = recognition::CoderType::bce;
    coder.bce_approximate = true;
    return;
  }
  try {
    coder.type = recognition::parse_coder_type(name);
  } catch (const Error&) {
    context.fail(node, field, "unknown coder '" + name + "' (vq, sc, llc, bce, bce-ann)");
  }
}

}  // namespace

void read_pipeline(const YAML::Node& node, const YamlContext& context, ScenarioSpec& spec) {
  recognition::PipelineOptions& p = spec.pipeline;
  // The twin's crops are small and the runs short: smaller defaults than the paper's K = 1024.
  p.dictionary.size = 128;
  p.dictionary.max_samples = 50'000;
  p.dictionary.max_iterations = 30;
  p.classifier.type = "rls";  // the incremental classifier: learning on the fly is one update
  p.threads = 1;              // deterministic timing; the machine is shared
  MapReader map(node, "pipeline", context);
  auto number = [&](const char* key, auto& target) {
    if (auto n = map.take(key); n) {
      using T = std::remove_reference_t<decltype(target)>;
      if constexpr (std::is_integral_v<T>) {
        target = static_cast<T>(as_int(n, map.field(key), context));
      } else {
        target = static_cast<T>(as_number(n, map.field(key), context));
      }
      spec.pipeline_keys[key] = target;
    }
  };
  if (auto n = map.take("coder"); n) {
    const std::string coder = as_string(n, map.field("coder"), context);
    set_coder(coder, p.coder, n, map.field("coder"), context);
    spec.pipeline_keys["coder"] = coder;
  }
  number("neighbours", p.coder.neighbours);
  number("sc_lambda", p.coder.lambda);
  if (auto n = map.take("pooling"); n) {
    p.pooling.type = as_string(n, map.field("pooling"), context);
    spec.pipeline_keys["pooling"] = p.pooling.type;
  }
  if (auto n = map.take("levels"); n) {
    p.pooling.levels = as_ints(n, map.field("levels"), context);
    spec.pipeline_keys["levels"] = p.pooling.levels;
  }
  number("mwl_clusters", p.pooling.mwl_clusters);
  number("mlcw_level", p.pooling.mlcw_level);
  number("mlcw_folds", p.pooling.mlcw_folds);
  number("dictionary_size", p.dictionary.size);
  number("dictionary_samples", p.dictionary.max_samples);
  number("dictionary_iterations", p.dictionary.max_iterations);
  if (auto n = map.take("classifier"); n) {
    p.classifier.type = as_string(n, map.field("classifier"), context);
    spec.pipeline_keys["classifier"] = p.classifier.type;
  }
  number("c", p.classifier.c);
  number("rls_lambda", p.classifier.lambda);
  if (auto n = map.take("weighted"); n) {
    p.classifier.weighted = as_bool(n, map.field("weighted"), context);
    spec.pipeline_keys["weighted"] = p.classifier.weighted;
  }
  number("step", p.sift.step);
  if (auto n = map.take("patch"); n) {
    p.sift.patch_sizes = {as_int(n, map.field("patch"), context)};
    spec.pipeline_keys["patch"] = p.sift.patch_sizes.front();
  }
  number("power", p.normalization.power);
  number("threads", p.threads);
  map.finish();
  set_seed(spec, spec.seed);
  try {
    p.check();
  } catch (const Error& e) {
    context.fail(node, "pipeline." + e.field().value_or(""), e.message());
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
    s.coders = as_strings(n, map.field("coders"), context);
    if (s.coders.empty()) context.fail(n, map.field("coders"), "needs at least one coder");
    for (size_t i = 0; i < s.coders.size(); ++i) {
      recognition::CoderOptions check;
      set_coder(s.coders[i], check, n[i], map.field("coders") + "[" + std::to_string(i) + "]",
                context);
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

bool parse_kind(const std::string& word, CommandKind& kind) {
  for (CommandKind k : {CommandKind::train, CommandKind::forget, CommandKind::what,
                        CommandKind::name, CommandKind::where, CommandKind::point,
                        CommandKind::touch, CommandKind::push, CommandKind::grasp}) {
    if (to_string(k) == word) {
      kind = k;
      return true;
    }
  }
  return false;
}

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

ScenarioCommand read_command(const YAML::Node& item, const std::string& field,
                             const YamlContext& context, const ScenarioSpec& spec) {
  ScenarioCommand command;
  command.line = item.Mark().line + 1;
  std::string word;
  YAML::Node body;  // the mapping of the long form (has_body), unused in the short forms
  bool has_body = false;
  std::string argument;
  if (item.IsScalar()) {
    std::istringstream words(item.Scalar());
    words >> word >> argument;
    std::string extra;
    if (words >> extra)
      context.fail(item, field, "expected '<command> <label>', got '" + item.Scalar() + "'");
  } else if (item.IsMap() && item.size() == 1) {
    word = item.begin()->first.as<std::string>();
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
  if (!parse_kind(word, command.kind)) {
    context.fail(item, field,
                 "unknown command '" + word +
                     "' (train, forget, what, name, where, point, touch, push, grasp)");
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
  if (spec.mode == ScenarioMode::stability) {
    context.fail(item, field, "the stability mode has no script (use the stability: section)");
  }
  if ((command.kind == CommandKind::train && !exploration) ||
      ((command.kind == CommandKind::name || command.kind == CommandKind::where ||
        is_action(command.kind)) &&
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
    default:
      break;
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
  if (command.label.empty() && command.kind != CommandKind::what) {
    context.fail(item, where, "missing the label");
  }
  return command;
}

}  // namespace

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
  nlohmann::json json = {{"name", spec.name},
                         {"file", spec.source_file},
                         {"mode", to_string(spec.mode)},
                         {"seed", spec.seed},
                         {"realtime", spec.realtime},
                         {"world", world},
                         {"pipeline", recognition::to_json(spec.pipeline)},
                         {"voting", {{"buffer", spec.voting.buffer}, {"share", spec.voting.share}}},
                         {"script", script},
                         {"criteria", criteria}};
  if (spec.mode == ScenarioMode::stability) {
    json["stability"] = {{"coders", spec.stability.coders},
                         {"shift", spec.stability.shift},
                         {"objects", spec.stability.objects},
                         {"seconds", spec.stability.seconds},
                         {"frame_stride", spec.stability.frame_stride}};
  }
  return json;
}

}  // namespace icub::scenarios
