// A scenario as the text of a scenario file (scenarios/rehearsal.hpp): what a rehearsal saves.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "scenarios/rehearsal.hpp"

namespace icub::scenarios {
namespace {

// Relative to the saved file's folder when it is near (as a shipped scenario names
// ../models/scenes/...), absolute when the path only climbs out of it.
std::string relative_to(const std::string& path, const std::string& directory) {
  if (path.empty()) return path;
  const std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
  const std::filesystem::path base =
      std::filesystem::absolute(directory.empty() ? "." : directory).lexically_normal();
  const std::filesystem::path relative = absolute.lexically_relative(base);
  int climbs = 0;
  for (const auto& part : relative) climbs += part == "..";
  return relative.empty() || climbs > 2 ? absolute.string() : relative.string();
}

// The shortest text that reads back as the same double.
std::string number_text(double value) {
  for (int digits = 6; digits <= std::numeric_limits<double>::max_digits10; ++digits) {
    std::ostringstream text;
    text.precision(digits);
    text << value;
    if (std::stod(text.str()) == value) return text.str();
  }
  return std::to_string(value);
}

void emit_json_scalar(YAML::Emitter& out, const nlohmann::json& value) {
  if (value.is_string())
    out << value.get<std::string>();
  else if (value.is_boolean())
    out << value.get<bool>();
  else if (value.is_number_integer())
    out << value.get<long long>();
  else if (value.is_number())
    out << number_text(value.get<double>());
  else if (value.is_array()) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& item : value) emit_json_scalar(out, item);
    out << YAML::EndSeq;
  } else {
    out << value.dump();
  }
}

void emit_command(YAML::Emitter& out, const ScenarioCommand& c) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << to_string(c.kind) << YAML::Value;
  out << YAML::Flow << YAML::BeginMap;
  switch (c.kind) {
    case CommandKind::place:
      out << YAML::Key << "object" << YAML::Value << c.object;
      out << YAML::Key << "x" << YAML::Value << number_text(c.x);
      out << YAML::Key << "y" << YAML::Value << number_text(c.y);
      break;
    case CommandKind::remove:
      out << YAML::Key << "object" << YAML::Value << c.object;
      break;
    case CommandKind::wait:
      out << YAML::Key << "seconds" << YAML::Value << number_text(c.seconds);
      break;
    default:
      if (!c.label.empty()) out << YAML::Key << "label" << YAML::Value << c.label;
      if (c.kind == CommandKind::name || c.kind == CommandKind::train ||
          (c.kind == CommandKind::what && !c.object.empty()))
        out << YAML::Key << "object" << YAML::Value << c.object;
      if (c.kind == CommandKind::what && !c.expect.empty())
        out << YAML::Key << "expect" << YAML::Value << c.expect;
      if ((c.kind == CommandKind::train || c.kind == CommandKind::what) && c.seconds > 0)
        out << YAML::Key << "seconds" << YAML::Value << number_text(c.seconds);
      if (c.day) out << YAML::Key << "day" << YAML::Value << *c.day;
  }
  if (c.outcome) out << YAML::Key << "outcome" << YAML::Value << YAML::DoubleQuoted << *c.outcome;
  out << YAML::EndMap << YAML::EndMap;
}

void emit_day(YAML::Emitter& out, const char* key, const sim::AcquisitionDay& day) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "index" << YAML::Value << day.index;
  out << YAML::Key << "seed" << YAML::Value << day.seed;
  out << YAML::Key << "clutter_objects" << YAML::Value << day.clutter_objects;
  out << YAML::Key << "camera_noise_sigma" << YAML::Value << number_text(day.camera_noise_sigma);
  out << YAML::Key << "camera_blur_sigma" << YAML::Value << number_text(day.camera_blur_sigma);
  out << YAML::Key << "object_day_look" << YAML::Value << day.object_day_look;
  out << YAML::Key << "light_intensity_jitter" << YAML::Value
      << number_text(day.light_intensity_jitter);
  out << YAML::EndMap;
}

}  // namespace

std::string scenario_yaml(const ScenarioSpec& spec, const std::string& directory) {
  if (spec.mode == ScenarioMode::stability)
    throw usage_error("a stability scenario has no script to write", "mode");
  const bool exploration = spec.mode != ScenarioMode::tabletop;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << spec.name;
  out << YAML::Key << "mode" << YAML::Value << to_string(spec.mode);
  out << YAML::Key << "seed" << YAML::Value << spec.seed;
  out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "scene" << YAML::Value << relative_to(spec.world.scene, directory);
  if (exploration) {
    emit_day(out, "day", spec.world.day);
    if (spec.world.test_day) emit_day(out, "test_day", *spec.world.test_day);
    out << YAML::Key << "frame_rate" << YAML::Value << number_text(spec.world.frame_rate);
    if (spec.world.calibration_error_px > 0) {
      out << YAML::Key << "calibration_error_px" << YAML::Value
          << number_text(spec.world.calibration_error_px);
    }
    if (!spec.world.objects.empty()) {
      out << YAML::Key << "objects" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& [label, object] : spec.world.objects)
        out << YAML::Key << label << YAML::Value << object;
      out << YAML::EndMap;
    }
  }
  if (spec.world.table_objects > 0)
    out << YAML::Key << "table_objects" << YAML::Value << spec.world.table_objects;
  if (spec.world.grasp_weld) out << YAML::Key << "grasp_weld" << YAML::Value << true;
  out << YAML::EndMap;
  if (!spec.pipeline_keys.empty()) {
    out << YAML::Key << "pipeline" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [key, value] : spec.pipeline_keys.items()) {
      out << YAML::Key << key << YAML::Value;
      emit_json_scalar(out, value);
    }
    out << YAML::EndMap;
  }
  if (!spec.recognizer.command.empty() || !spec.recognizer.plugin.empty()) {
    out << YAML::Key << "recognizer" << YAML::Value << YAML::BeginMap;
    if (!spec.recognizer.plugin.empty()) {
      out << YAML::Key << "plugin" << YAML::Value << relative_to(spec.recognizer.plugin, directory);
    } else {
      out << YAML::Key << "command" << YAML::Value << YAML::Flow << spec.recognizer.command;
      out << YAML::Key << "timeout_ms" << YAML::Value << spec.recognizer.timeout_ms;
    }
    out << YAML::EndMap;
  }
  if (exploration) {
    out << YAML::Key << "voting" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
        << "buffer" << YAML::Value << spec.voting.buffer << YAML::Key << "share" << YAML::Value
        << number_text(spec.voting.share) << YAML::EndMap;
  }
  out << YAML::Key << "script" << YAML::Value << YAML::BeginSeq;
  for (const auto& command : spec.script) emit_command(out, command);
  out << YAML::EndSeq;
  if (!spec.criteria.empty()) {
    out << YAML::Key << "criteria" << YAML::Value << YAML::BeginSeq;
    for (const auto& c : spec.criteria) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "metric" << YAML::Value << c.metric
          << YAML::Key << "op" << YAML::Value << YAML::DoubleQuoted << c.op << YAML::Key << "value"
          << YAML::Value << number_text(c.value);
      if (!c.units.empty()) out << YAML::Key << "units" << YAML::Value << c.units;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  if (!out.good()) throw Error("cannot write the scenario as YAML: " + out.GetLastError());
  return std::string("# Recorded by icub-twin rehearse; replay: icub-twin run <this file>\n") +
         out.c_str() + "\n";
}

void Rehearsal::save(const std::string& path) const {
  std::error_code error;
  if (path.empty() || std::filesystem::is_directory(path, error))
    throw usage_error("save needs a file name, e.g. save my-rehearsal.yaml", "save");
  const std::filesystem::path target(path);
  const std::string directory = target.parent_path().string();
  const std::string text =
      scenario_yaml(recording(target.stem().string()), directory.empty() ? "." : directory);
  write_file_atomically(path, text);
}

}  // namespace icub::scenarios
