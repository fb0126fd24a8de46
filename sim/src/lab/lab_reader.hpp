// The strict YAML reader of a scene's `lab:` section (private to libsim, called by
// sim/src/model/scene_spec.cpp). Each item is checked as it is read, so an error names
// the file, the item's line and the field.
#pragma once

#include <yaml-cpp/yaml.h>

#include "common/strict_yaml.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::sim::detail {

// `room` must already be read: the props are checked against it.
void read_lab(const YAML::Node& node, const yaml::YamlContext& context, const RoomSpec& room,
              LabSpec& lab);

}  // namespace icub::sim::detail
