// The strict YAML reader of a scene's `people:` list (private to libsim, called by
// sim/src/model/scene_spec.cpp). Each person is checked as it is read (check_person), so an
// error names the file, the person's line and the field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <vector>

#include "common/strict_yaml.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::sim::detail {

// `room` must already be read: the people are checked against it.
void read_people(const YAML::Node& node, const yaml::YamlContext& context, const RoomSpec& room,
                 std::vector<PersonSpec>& people);

}  // namespace icub::sim::detail
