// Analytic inverse kinematics of a two-link arm (shoulder–elbow–wrist), for the kinematic people
// of sim/model/person_fragment.hpp.
//
// The elbow lies on the circle of points at `upper` from the shoulder and `fore` from the wrist;
// its distance along the shoulder–wrist line comes from the law of cosines, and the swivel about
// that line picks the point of the circle furthest along `elbow_hint` (a person's elbow hangs
// down and out). A wrist out of reach is pulled onto the sphere of reach (`reached` false); one
// too close to the shoulder is pushed out to the smallest distance the arm can fold to.
//
//   ArmIk arm = solve_arm_ik(shoulder, wrist, 0.29, 0.26, Eigen::Vector3d(0, -0.5, -1));
#pragma once

#include <Eigen/Core>

namespace icub::sim {

struct ArmIk {
  Eigen::Vector3d elbow = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();  // the target, or the nearest reachable point
  bool reached = false;                             // the wrist is at the target
};

ArmIk solve_arm_ik(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& wrist_target,
                   double upper, double fore, const Eigen::Vector3d& elbow_hint);

}  // namespace icub::sim
