// Geometry and wording shared by the table-top actions (tabletop_actions.cpp: motions, point,
// touch; tabletop_push_grasp.cpp: push, grasp). Internal to scenarios/src.
//
//   const Eigen::Vector3d towards_middle = inward(sim::Side::right);   // +y
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "tabletop/tabletop_actions.hpp"

namespace icub::scenarios::tabletop_geometry {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPointTolerance = 0.03;
constexpr double kMoveTarget = 0.05, kMoveOthers = 0.01, kLift = 0.05;

// +y for the right arm, -y for the left: the direction from the arm's side towards the middle.
inline Eigen::Vector3d inward(sim::Side side) {
  return Eigen::Vector3d(0, side == sim::Side::right ? 1.0 : -1.0, 0);
}

inline std::string centimetres(double metres) {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed << metres * 100 << " cm";
  return out.str();
}

inline std::string side_name(sim::Side side) {
  return side == sim::Side::right ? "right" : "left";
}

// Palm height for side actions: the lower edge of the hand clears the table.
inline double side_palm_height(const ActionTarget& t) {
  return t.table_height + std::clamp(0.5 * t.size.z(), 0.05, 0.07);
}

// Fingers forward, sloping down 20°: with a level hand the forearm of a near reach scrapes the
// table's surface.
inline Eigen::Vector3d side_fingers() {
  return Eigen::Vector3d(std::cos(20 * kPi / 180), 0, -std::sin(20 * kPi / 180));
}

constexpr double kSettle = 0.35;  // wait after each motion: the servos lag their trajectories

}  // namespace icub::scenarios::tabletop_geometry
