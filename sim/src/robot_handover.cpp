#include "robot_handover.hpp"

#include <algorithm>
#include <array>

namespace icub::sim::detail {

namespace {
constexpr double kTowardsWrist = 0.03;  // m, object centre from the palm centre along -x
constexpr double kPalmGap = 0.003;      // m, between the palm surface and the object
}  // namespace

Eigen::Isometry3d handover_grasp(const Eigen::Vector3d& size) {
  std::array<int, 3> axes{0, 1, 2};  // object axes, by increasing extent (stable for ties)
  std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return size[a] < size[b]; });
  Eigen::Matrix3d hand_from_object = Eigen::Matrix3d::Zero();  // columns: object axes in hand
  hand_from_object(2, axes[0]) = 1.0;                          // smallest: across the palm
  hand_from_object(0, axes[1]) = 1.0;                          // middle: along the fingers
  hand_from_object(1, axes[2]) = 1.0;  // largest: the fingers' wrapping axis
  if (hand_from_object.determinant() < 0.0) hand_from_object.col(axes[1]) *= -1.0;
  const Eigen::Vector3d centre_in_hand(-kTowardsWrist, 0.0, 0.5 * size[axes[0]] + kPalmGap);
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  grasp.linear() = hand_from_object;
  grasp.translation() = centre_in_hand - hand_from_object * box_centre(size);
  return grasp;
}

}  // namespace icub::sim::detail
