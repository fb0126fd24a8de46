// Finger grip (private to libsim): closes a three-phalanx finger round an object's surface, as
// a hand closes, with the object sensed by casting rays (demonstrator_fragment.cpp).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>

namespace icub::sim::detail {

// A finger in the world: its knuckle, the direction it points when open, the direction it
// closes towards (perpendicular to `open`), its phalanges from the knuckle out.
struct FingerChain {
  Eigen::Vector3d knuckle = Eigen::Vector3d::Zero();
  Eigen::Vector3d open = Eigen::Vector3d::UnitX();
  Eigen::Vector3d closing = Eigen::Vector3d::UnitZ();
  std::array<double, 3> length{0.045, 0.028, 0.022};
  std::array<double, 3> radius{0.009, 0.0085, 0.008};
};

// Distance along a unit direction from a point to the object's surface, or < 0 if the ray
// misses it.
using SurfaceRay = std::function<double(const Eigen::Vector3d& from, const Eigen::Vector3d& unit)>;

// The finger's joint angles (each joint's bend, rad, ≥ `rest`): each joint closes until one of
// the phalanges beyond it touches the surface, then the joint after the touching phalanx closes,
// and so on, so the finger wraps the object's shape; a joint that touches nothing closes to
// `most`.
std::array<double, 3> close_finger(const FingerChain& finger, const SurfaceRay& ray,
                                   double rest = 0.1, double most = 1.75);

// The knuckle and the three joints' ends (points[3] is the fingertip's axis end).
std::array<Eigen::Vector3d, 4> finger_points(const FingerChain& finger,
                                             const std::array<double, 3>& angles);

}  // namespace icub::sim::detail
