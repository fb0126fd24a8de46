// The parts of the scenario-file reader shared between scenario_spec.cpp (top level, world,
// voting, criteria) and scenario_script_reader.cpp (pipeline, stability, script); private to
// libscenarios.
#pragma once

#include <string>

#include "common/strict_yaml.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::scenarios {

void read_pipeline(const YAML::Node& node, const yaml::YamlContext& context, ScenarioSpec& spec);
void read_stability(const YAML::Node& node, const yaml::YamlContext& context, ScenarioSpec& spec);
// Needs spec.mode, spec.world.objects and the defaults to be read already.
void read_script(const YAML::Node& node, const yaml::YamlContext& context, ScenarioSpec& spec);
// Fails (naming the closest names) unless `name` is in the built-in object catalogue.
void check_catalogue_object(const std::string& name, const YAML::Node& node,
                            const std::string& field, const yaml::YamlContext& context);

}  // namespace icub::scenarios
