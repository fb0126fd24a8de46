// Two-link arm inverse kinematics (sim/model/arm_ik.hpp).
#include "sim/model/arm_ik.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace icub::sim {

ArmIk solve_arm_ik(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& wrist_target,
                   double upper, double fore, const Eigen::Vector3d& elbow_hint) {
  ArmIk result;
  Eigen::Vector3d axis = wrist_target - shoulder;
  double distance = axis.norm();
  if (distance < 1e-9) {
    axis = -Eigen::Vector3d::UnitZ();
    distance = 0.0;
  } else {
    axis /= distance;
  }
  // Reach: a little short of straight and of fully folded, so the elbow stays defined.
  const double longest = (upper + fore) * (1.0 - 1e-6);
  const double shortest = std::abs(upper - fore) + 1e-6 * (upper + fore);
  const double reach = std::clamp(distance, shortest, longest);
  result.reached = std::abs(reach - distance) < 1e-9;
  result.wrist = shoulder + reach * axis;
  // Law of cosines: the elbow's distance along the axis and from it.
  const double along = (reach * reach + upper * upper - fore * fore) / (2.0 * reach);
  const double radius = std::sqrt(std::max(0.0, upper * upper - along * along));
  Eigen::Vector3d swivel = elbow_hint - elbow_hint.dot(axis) * axis;
  if (swivel.norm() < 1e-9) swivel = axis.unitOrthogonal();
  result.elbow = shoulder + along * axis + radius * swivel.normalized();
  return result;
}

}  // namespace icub::sim
