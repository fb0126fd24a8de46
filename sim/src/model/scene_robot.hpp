// Scene robot (private to libsim): the robot part of a scene, from RobotSpec through the robot
// loader (sim/model/robot_description.hpp, sim/model/robot_fragment.hpp).
#pragma once

#include <string>

#include "sim/model/mjcf_fragment.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::sim::detail {

struct RobotPart {
  MjcfFragment fragment;
  std::string root_body;  // every body of the robot is at or below it
};

// Loads the URDF (spec.urdf_path or the twin's own) and generates the robot with the spec's eye
// cameras. Without `camera_fx`, fx scales the robot's default focal length with the image height.
RobotPart robot_part(const RobotSpec& robot);

}  // namespace icub::sim::detail
