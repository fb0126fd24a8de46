// ArmController — reaches a Cartesian position (and optionally an orientation) of the hand
// with damped-least-squares inverse kinematics on MuJoCo Jacobians, then moves there along a
// minimum-jerk joint trajectory (like the iCub Cartesian controller, paper §2.2 "point, touch,
// push, grasp").
//
// reach() solves   dq = Jᵀ (J Jᵀ + λ² I)⁻¹ e   iteratively on a scratch mjData (mj_jacSite on
// the hand DH frame site; e = position error, plus `orientation_weight` × the axis-angle
// orientation error when an orientation is asked), clipping to the joint limits and freezing
// joints that sit on a limit; several deterministic starting postures are tried. The result
// says whether the target was reached (residual within tolerance) and how far it stayed; an
// unreachable target is approached as closely as the solver could (the arm still moves to the
// best posture found). Torso joints join the chain when `use_torso` is set.
//
//   ArmController arm(*model, robot, Side::right);
//   ReachResult r = arm.reach(*data, {0.3, -0.15, 0.75}, std::nullopt, data->time);
//   if (r.status == ReachStatus::unreachable) ... r.position_residual ...
//   while (...) { arm.update(*model, *data, data->time); mj_step(model, data); }
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim/runtime/mujoco_model.hpp"
#include "sim/runtime/robot.hpp"

namespace icub::sim {

struct ArmControllerOptions {
  double trajectory_time = 1.5;         // joint-space minimum-jerk duration [s]
  double damping = 0.03;                // λ of the damped least squares [m]
  int max_iterations = 400;             // IK iterations per starting posture
  double max_step = 0.15;               // largest joint change per IK iteration [rad]
  double position_tolerance = 0.002;    // reached when the position residual is below [m]
  double orientation_tolerance = 0.08;  // ... and the orientation residual below [rad]
  double orientation_weight = 0.15;     // metres of error per radian of orientation error
  bool use_torso = false;               // include torso_pitch/roll/yaw in the chain
  void check() const;
};

enum class ReachStatus { reached, unreachable };

struct ReachResult {
  ReachStatus status = ReachStatus::unreachable;
  double position_residual = 0.0;     // |target - hand| of the solution [m]
  double orientation_residual = 0.0;  // angle between target and hand orientations [rad]
  std::vector<std::string> joints;    // the chain, in order
  std::vector<double> solution;       // joint angles of the solution [rad]
};

class ArmController {
 public:
  ArmController(const mjModel& model, const Robot& robot, Side side,
                ArmControllerOptions options = {});

  // Solves for the hand DH frame at `position` (world) [with `orientation`: columns = hand
  // axes in the world] and starts the motion at time t.
  ReachResult reach(const mjData& data, const Eigen::Vector3d& position,
                    const std::optional<Eigen::Matrix3d>& orientation, double t);
  // Solves only (no motion).
  ReachResult solve(const mjData& data, const Eigen::Vector3d& position,
                    const std::optional<Eigen::Matrix3d>& orientation);
  // Writes the chain's targets (ctrl) for time t.
  void update(const mjModel& model, mjData& data, double t);
  bool motion_done(double t) const;
  const std::vector<std::string>& chain() const { return chain_; }

 private:
  ReachResult solve_from(const std::vector<double>& start, const Eigen::Vector3d& position,
                         const std::optional<Eigen::Matrix3d>& orientation);

  const mjModel* model_;
  const Robot* robot_;
  Side side_;
  ArmControllerOptions options_;
  DataPtr scratch_;
  std::vector<std::string> chain_;
  std::vector<int> dofs_;
  bool active_ = false;
  double t0_ = 0.0;
  std::vector<double> start_, goal_;
};

}  // namespace icub::sim
