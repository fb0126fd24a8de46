// Reading scenario files (scenarios/scenario_spec.hpp): the top level, the world, the voting and
// the criteria; the pipeline keys and the script are read in scenario_script_reader.cpp.
#include "scenarios/scenario_spec.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/strict_yaml.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "spec/scenario_spec_reader.hpp"

namespace icub::scenarios {

using namespace yaml;

void VotingOptions::check() const {
  if (buffer < 1 || buffer > 1000) throw usage_error("must lie in [1, 1000] frames", "buffer");
  if (!(share > 0 && share <= 1)) throw usage_error("must lie in (0, 1]", "share");
}

namespace {

sim::AcquisitionDay read_day(const YAML::Node& node, const std::string& field,
                             const YamlContext& context) {
  sim::AcquisitionDay day;
  MapReader map(node, field, context);
  if (auto n = map.take("index"); n) day.index = as_int(n, map.field("index"), context);
  if (auto n = map.take("seed"); n) {
    day.seed = as_seed(n, map.field("seed"), context);
  }
  if (auto n = map.take("clutter_objects"); n) {
    day.clutter_objects = as_int(n, map.field("clutter_objects"), context);
  }
  if (auto n = map.take("camera_noise_sigma"); n) {
    day.camera_noise_sigma = as_number(n, map.field("camera_noise_sigma"), context);
  }
  if (auto n = map.take("camera_blur_sigma"); n) {
    day.camera_blur_sigma = as_number(n, map.field("camera_blur_sigma"), context);
  }
  if (auto n = map.take("object_day_look"); n) {
    day.object_day_look = as_bool(n, map.field("object_day_look"), context);
  }
  if (auto n = map.take("light_intensity_jitter"); n) {
    day.light_intensity_jitter = as_number(n, map.field("light_intensity_jitter"), context);
  }
  map.finish();
  try {
    day.check();
  } catch (const Error& e) {
    context.fail(node, field + "." + e.field().value_or(""), e.message());
  }
  return day;
}

std::string resolve_path(const std::string& path, const std::string& base_directory) {
  if (path.empty()) return path;
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_directory.empty()) return p.string();
  return (std::filesystem::path(base_directory) / p).lexically_normal().string();
}

void read_world(const YAML::Node& node, const YamlContext& context,
                const std::string& base_directory, WorldOptions& world) {
  MapReader map(node, "world", context);
  if (auto n = map.take("scene"); n) {
    world.scene = resolve_path(as_string(n, map.field("scene"), context), base_directory);
    std::error_code error;
    if (!world.scene.empty() && !std::filesystem::exists(world.scene, error)) {
      context.fail(n, map.field("scene"), "no such scene file: " + world.scene);
    }
  }
  if (auto n = map.take("day"); n) world.day = read_day(n, map.field("day"), context);
  if (auto n = map.take("test_day"); n)
    world.test_day = read_day(n, map.field("test_day"), context);
  if (auto n = map.take("frame_rate"); n) {
    world.frame_rate = as_number(n, map.field("frame_rate"), context);
    if (!(world.frame_rate >= 1 && world.frame_rate <= 200)) {
      context.fail(n, map.field("frame_rate"), "must lie in [1, 200] frames per second");
    }
  }
  if (auto n = map.take("calibration_error_px"); n) {
    world.calibration_error_px = as_number(n, map.field("calibration_error_px"), context);
    if (world.calibration_error_px < 0 || world.calibration_error_px > 50) {
      context.fail(n, map.field("calibration_error_px"), "must lie in [0, 50] px");
    }
  }
  if (auto n = map.take("table_objects"); n) {
    world.table_objects = as_int(n, map.field("table_objects"), context);
    if (world.table_objects < 0 || world.table_objects > 20) {
      context.fail(n, map.field("table_objects"), "must lie in [0, 20]");
    }
  }
  if (auto n = map.take("grasp_weld"); n)
    world.grasp_weld = as_bool(n, map.field("grasp_weld"), context);
  if (auto n = map.take("objects"); n) {
    MapReader objects(n, map.field("objects"), context);
    for (const auto& entry : n) {
      const std::string label = entry.first.as<std::string>();
      const std::string object = as_string(objects.take(label), objects.field(label), context);
      check_catalogue_object(object, entry.second, objects.field(label), context);
      world.objects[label] = object;
    }
    objects.finish();
  }
  map.finish();
}

VotingOptions read_voting(const YAML::Node& node, const YamlContext& context) {
  VotingOptions voting;
  MapReader map(node, "voting", context);
  if (auto n = map.take("buffer"); n) voting.buffer = as_int(n, map.field("buffer"), context);
  if (auto n = map.take("share"); n) voting.share = as_number(n, map.field("share"), context);
  map.finish();
  try {
    voting.check();
  } catch (const Error& e) {
    const std::string key = e.field().value_or("");
    context.fail(node[key], "voting." + key, e.message());
  }
  return voting;
}

std::vector<CriterionSpec> read_criteria(const YAML::Node& node, const YamlContext& context) {
  if (!node.IsSequence()) context.fail(node, "criteria", "expected a list of criteria");
  std::vector<CriterionSpec> criteria;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string field = "criteria[" + std::to_string(i) + "]";
    MapReader map(node[i], field, context);
    CriterionSpec criterion;
    criterion.line = node[i].Mark().line + 1;
    const auto metric = map.take("metric");
    if (!metric) context.fail(node[i], map.field("metric"), "missing (a metric name)");
    criterion.metric = as_string(metric, map.field("metric"), context);
    const auto op = map.take("op");
    if (!op) context.fail(node[i], map.field("op"), "missing (>=, >, <=, <, == or !=)");
    criterion.op = as_string(op, map.field("op"), context);
    static const std::set<std::string> ops{">=", ">", "<=", "<", "==", "!="};
    if (!ops.contains(criterion.op)) {
      context.fail(op, map.field("op"),
                   "unknown comparison '" + criterion.op + "' (use >=, >, <=, <, ==, !=)");
    }
    const auto value = map.take("value");
    if (!value) context.fail(node[i], map.field("value"), "missing (the threshold)");
    criterion.value = as_number(value, map.field("value"), context);
    if (auto n = map.take("units"); n) criterion.units = as_string(n, map.field("units"), context);
    map.finish();
    criteria.push_back(criterion);
  }
  return criteria;
}

}  // namespace

void check_catalogue_object(const std::string& name, const YAML::Node& node,
                            const std::string& field, const YamlContext& context) {
  if (sim::ObjectCatalogue::builtin().contains(name)) return;
  std::vector<std::string> names;
  for (const auto& object : sim::ObjectCatalogue::builtin().objects()) names.push_back(object.name);
  std::string message = "'" + name + "' is not in the object catalogue";
  const auto close = sim::close_names(name, names, 3);
  if (!close.empty()) {
    message += " (closest:";
    for (const auto& c : close) message += " " + c;
    message += ")";
  }
  context.fail(node, field, message);
}

ScenarioSpec parse_scenario_spec(const std::string& yaml_text, const std::string& source_name,
                                 const std::string& base_directory) {
  const YamlContext context{source_name};
  const YAML::Node root = yaml::load_yaml(yaml_text, source_name);
  ScenarioSpec spec;
  spec.source_file = source_name;
  MapReader map(root, "", context);
  const auto name = map.take("name");
  if (!name) context.fail(root, "name", "missing (the scenario's name)");
  spec.name = as_string(name, "name", context);
  const auto mode = map.take("mode");
  if (!mode) context.fail(root, "mode", "missing (human, robot, table-top or stability)");
  try {
    spec.mode = kScenarioModeNames.parse(as_string(mode, "mode", context));
  } catch (const Error& e) {
    if (e.file()) throw;
    context.fail(mode, "mode", e.message());
  }
  if (auto n = map.take("seed"); n) {
    spec.seed = as_seed(n, "seed", context);
  }
  if (auto n = map.take("realtime"); n) spec.realtime = as_bool(n, "realtime", context);
  if (auto n = map.take("world"); n) read_world(n, context, base_directory, spec.world);
  if (auto n = map.take("pipeline"); n)
    read_pipeline(n, context, spec);
  else
    read_pipeline(YAML::Load("{}"), context, spec);
  if (auto n = map.take("recognizer"); n) {
    MapReader recognizer(n, "recognizer", context);
    const auto command = recognizer.take("command");
    const auto plugin = recognizer.take("plugin");
    if (!command == !plugin)
      context.fail(n, "recognizer", "give either command (a program) or plugin (a shared library)");
    if (plugin) {
      spec.recognizer.plugin = as_string(plugin, "recognizer.plugin", context);
      const std::filesystem::path path(spec.recognizer.plugin);
      if (path.is_relative() && path.has_parent_path() && !base_directory.empty())
        spec.recognizer.plugin = (std::filesystem::path(base_directory) / path).string();
    } else {
      spec.recognizer.command = as_strings(command, "recognizer.command", context);
      if (spec.recognizer.command.empty() || spec.recognizer.command.front().empty())
        context.fail(command, "recognizer.command", "needs at least the program");
    }
    if (auto t = recognizer.take("timeout_ms"); t)
      spec.recognizer.timeout_ms = as_int(t, "recognizer.timeout_ms", context, 1, 600000);
    recognizer.finish();
  }
  if (auto n = map.take("voting"); n) spec.voting = read_voting(n, context);
  if (auto n = map.take("defaults"); n) {
    MapReader defaults(n, "defaults", context);
    for (const char* key : {"train_seconds", "what_seconds"}) {
      if (auto v = defaults.take(key); v) {
        const double seconds = as_number(v, defaults.field(key), context);
        if (!(seconds > 0 && seconds <= 600))
          context.fail(v, defaults.field(key), "must lie in (0, 600] s");
        (std::string(key) == "train_seconds" ? spec.train_seconds : spec.what_seconds) = seconds;
      }
    }
    defaults.finish();
  }
  if (auto n = map.take("stability"); n) read_stability(n, context, spec);
  const auto script = map.take("script");
  if (script) read_script(script, context, spec);
  if (spec.mode != ScenarioMode::stability && spec.script.empty()) {
    context.fail(script ? script : root, "script", "missing or empty (the teacher's commands)");
  }
  if (spec.mode == ScenarioMode::stability && spec.stability.objects.empty()) {
    context.fail(root, "stability.objects", "the stability mode needs at least one object");
  }
  if (auto n = map.take("criteria"); n) spec.criteria = read_criteria(n, context);
  map.finish();
  return spec;
}

ScenarioSpec load_scenario_spec(const std::string& path) {
  return parse_scenario_spec(yaml::read_yaml_file(path, "scenario file"), path,
                             std::filesystem::path(path).parent_path().string());
}

std::string shipped_scenarios_directory() {
  // models/scenes/tabletop.yaml → <source>/scenarios
  return (std::filesystem::path(sim::default_scene_path())
              .parent_path()
              .parent_path()
              .parent_path() /
          "scenarios")
      .lexically_normal()
      .string();
}

}  // namespace icub::scenarios
