#include "sim/control/gaze_controller.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "sim/control/minimum_jerk.hpp"

namespace icub::sim {
namespace {

constexpr const char* kNeck[3] = {"neck_yaw", "neck_pitch", "neck_roll"};
constexpr const char* kEyes[3] = {"eyes_tilt", "l_eye_pan", "r_eye_pan"};
constexpr double kStep = 1e-5;  // finite-difference step [rad]

}  // namespace

void GazeControllerOptions::check() const {
  if (!(neck_time > 0.0)) throw usage_error("must be positive", "GazeControllerOptions.neck_time");
  if (!(eyes_time > 0.0)) throw usage_error("must be positive", "GazeControllerOptions.eyes_time");
  if (solver_iterations < 1)
    throw usage_error("must be >= 1", "GazeControllerOptions.solver_iterations");
  if (tracking_iterations < 1)
    throw usage_error("must be >= 1", "GazeControllerOptions.tracking_iterations");
  if (!(max_version > 0.0))
    throw usage_error("must be positive", "GazeControllerOptions.max_version");
  if (!(max_vergence > 0.0))
    throw usage_error("must be positive", "GazeControllerOptions.max_vergence");
}

GazeController::GazeController(const mjModel& model, const Robot& robot,
                               GazeControllerOptions options)
    : model_(&model), robot_(&robot), options_(options), scratch_(make_data(model)) {
  options_.check();
}

void GazeController::set_scratch_posture(const mjData& data) {
  std::copy(data.qpos, data.qpos + model_->nq, scratch_->qpos);
}

void GazeController::apply(const char* joint, double value) {
  scratch_->qpos[robot_->qpos_address(joint)] = value;
}

Eigen::Vector4d GazeController::eye_errors(const Eigen::Vector3d& point) {
  mj_kinematics(model_, scratch_.get());
  mj_camlight(model_, scratch_.get());
  Eigen::Vector4d e;
  int k = 0;
  for (Side side : {Side::left, Side::right}) {
    const int cam = robot_->eye_camera(side);
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> r(scratch_->cam_xmat + 9 * cam);
    const Eigen::Vector3d p(scratch_->cam_xpos[3 * cam], scratch_->cam_xpos[3 * cam + 1],
                            scratch_->cam_xpos[3 * cam + 2]);
    const Eigen::Vector3d c = r.transpose() * (point - p);
    e[k++] = std::atan2(c.x(), -c.z());
    e[k++] = std::atan2(c.y(), -c.z());
  }
  return e;
}

std::array<double, 3> GazeController::solve_eyes(const mjData& data, const Eigen::Vector3d& point,
                                                 std::array<double, 3> x, int iterations) {
  set_scratch_posture(data);
  for (int it = 0; it < iterations; ++it) {
    for (int k = 0; k < 3; ++k) apply(kEyes[k], x[k]);
    const Eigen::Vector4d e = eye_errors(point);
    Eigen::Matrix<double, 4, 3> j;
    for (int k = 0; k < 3; ++k) {
      apply(kEyes[k], x[k] + kStep);
      j.col(k) = (eye_errors(point) - e) / kStep;
      apply(kEyes[k], x[k]);
    }
    const Eigen::Matrix3d normal = j.transpose() * j + 1e-6 * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d dx = -normal.ldlt().solve(j.transpose() * e);
    for (int k = 0; k < 3; ++k) x[k] += dx[k];
    // Version / vergence limits of the real robot, then the joint limits.
    EyeVersionVergence vv = eye_version_vergence({x[1], x[2]});
    vv.version = std::clamp(vv.version, -options_.max_version, options_.max_version);
    vv.vergence = std::clamp(vv.vergence, 0.0, options_.max_vergence);
    const EyePans pans = eye_pans(vv);
    x = {robot_->clamp_to_limits(kEyes[0], x[0]), robot_->clamp_to_limits(kEyes[1], pans.left),
         robot_->clamp_to_limits(kEyes[2], pans.right)};
  }
  return x;
}

void GazeController::look_at(const mjData& data, const Eigen::Vector3d& point, double t) {
  point_ = point;
  t0_ = t;
  active_ = true;
  for (int k = 0; k < 3; ++k) {
    neck_start_[k] = robot_->position(data, kNeck[k]);
    eyes_start_[k] = robot_->position(data, kEyes[k]);
  }
  neck_goal_ = neck_start_;
  if (options_.use_neck) {
    // Neck yaw and pitch that centre the point with the eyes straight ahead, roll 0.
    set_scratch_posture(data);
    for (int k = 0; k < 3; ++k) apply(kEyes[k], 0.0);
    std::array<double, 2> x = {neck_start_[0], neck_start_[1]};
    apply(kNeck[2], 0.0);
    for (int it = 0; it < options_.solver_iterations; ++it) {
      apply(kNeck[0], x[0]);
      apply(kNeck[1], x[1]);
      const Eigen::Vector4d e4 = eye_errors(point);
      const Eigen::Vector2d e((e4[0] + e4[2]) / 2.0, (e4[1] + e4[3]) / 2.0);
      Eigen::Matrix2d j;
      for (int k = 0; k < 2; ++k) {
        apply(kNeck[k], x[k] + kStep);
        const Eigen::Vector4d f4 = eye_errors(point);
        j.col(k) = (Eigen::Vector2d((f4[0] + f4[2]) / 2.0, (f4[1] + f4[3]) / 2.0) - e) / kStep;
        apply(kNeck[k], x[k]);
      }
      const Eigen::Matrix2d normal = j.transpose() * j + 1e-6 * Eigen::Matrix2d::Identity();
      const Eigen::Vector2d dx = -normal.ldlt().solve(j.transpose() * e);
      for (int k = 0; k < 2; ++k) x[k] = robot_->clamp_to_limits(kNeck[k], x[k] + dx[k]);
    }
    neck_goal_ = {x[0], x[1], robot_->clamp_to_limits(kNeck[2], 0.0)};
  }
  eyes_solution_ = solve_eyes(data, point, eyes_start_, options_.solver_iterations);
}

void GazeController::update(const mjModel& model, mjData& data, double t) {
  (void)model;
  if (!active_) return;
  const double s_neck = minimum_jerk(t - t0_, options_.neck_time);
  for (int k = 0; k < 3; ++k)
    robot_->set_target(data, kNeck[k], neck_start_[k] + (neck_goal_[k] - neck_start_[k]) * s_neck);
  eyes_solution_ = solve_eyes(data, point_, eyes_solution_, options_.tracking_iterations);
  const double s_eyes = minimum_jerk(t - t0_, options_.eyes_time);
  for (int k = 0; k < 3; ++k)
    robot_->set_target(data, kEyes[k],
                       eyes_start_[k] + (eyes_solution_[k] - eyes_start_[k]) * s_eyes);
}

bool GazeController::motion_done(double t) const {
  return !active_ || t - t0_ >= std::max(options_.neck_time, options_.eyes_time);
}

}  // namespace icub::sim
