// Pose — a rigid placement (position and orientation) of a frame in its parent frame: URDF
// origins, object and body poses, trajectory samples.
#pragma once

#include <Eigen/Geometry>

namespace icub::sim {

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

}  // namespace icub::sim
