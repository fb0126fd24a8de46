// GazeController — fixates a 3-D point with the neck and the eyes, like the iCub gaze
// controller (paper §2.1: 3-DoF neck, common eye tilt, independent pans).
//
// look_at() solves the final neck posture (yaw and pitch with the eyes centred, roll 0) by
// Gauss-Newton on the eye cameras' view of the point (finite-difference Jacobians on a scratch
// mjData, so any URDF with the official names works), clipped to the joint limits. The neck then
// follows a minimum-jerk trajectory of `neck_time`; at every update the eyes are solved for the
// point from the CURRENT neck and torso posture (tilt + both pans, vergence from the two
// cameras), reached with a minimum-jerk profile of `eyes_time` and then tracked, so the eyes
// land on the target first and stay on it while the neck completes its motion (as the real
// controller's vestibulo-ocular compensation does). Version and vergence are clipped to
// the real robot's ±30° / 0..45° (docs/robot.md#head-and-eyes).
//
//   GazeController gaze(*model, robot);
//   gaze.look_at(*data, {0.4, 0.0, 0.7}, data->time);
//   while (...) { gaze.update(*model, *data, data->time); mj_step(model, data); }
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>

#include "sim/runtime/mujoco_model.hpp"
#include "sim/runtime/robot.hpp"

namespace icub::sim {

struct GazeControllerOptions {
  double neck_time = 0.75;      // neck movement time [s] (iCub gaze controller default)
  double eyes_time = 0.25;      // eye movement time [s] (iCub gaze controller default)
  bool use_neck = true;         // false: eyes only, the neck holds its posture
  int solver_iterations = 8;    // Gauss-Newton iterations of look_at's neck solution
  int tracking_iterations = 2;  // Gauss-Newton iterations of the eyes per update
  double max_version = 30.0 * 3.14159265358979323846 / 180.0;   // |version| limit [rad]
  double max_vergence = 45.0 * 3.14159265358979323846 / 180.0;  // vergence limit [rad]
  void check() const;
};

class GazeController {
 public:
  GazeController(const mjModel& model, const Robot& robot, GazeControllerOptions options = {});

  // Starts a fixation of `point` (world) at time t from the current posture in `data`.
  void look_at(const mjData& data, const Eigen::Vector3d& point, double t);
  // Writes the head and eye targets (ctrl) for time t.
  void update(const mjModel& model, mjData& data, double t);
  bool active() const { return active_; }
  bool motion_done(double t) const;
  const Eigen::Vector3d& fixation_point() const { return point_; }
  // Eye angles (tilt, left pan, right pan) fixating `point` from the posture in `data`.
  std::array<double, 3> solve_eyes(const mjData& data, const Eigen::Vector3d& point,
                                   std::array<double, 3> start, int iterations);

 private:
  // Angular image error of the point in both eyes (left x, left y, right x, right y) [rad].
  Eigen::Vector4d eye_errors(const Eigen::Vector3d& point);
  void set_scratch_posture(const mjData& data);
  void apply(const char* joint, double value);

  const mjModel* model_;
  const Robot* robot_;
  GazeControllerOptions options_;
  DataPtr scratch_;
  bool active_ = false;
  double t0_ = 0.0;
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero();
  std::array<double, 3> neck_start_{}, neck_goal_{};
  std::array<double, 3> eyes_start_{}, eyes_solution_{};
};

}  // namespace icub::sim
