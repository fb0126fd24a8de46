#include "sim/control/arm_controller.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "sim/control/minimum_jerk.hpp"

namespace icub::sim {
namespace {

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.axis() * aa.angle();
}

}  // namespace

void ArmControllerOptions::check() const {
  if (!(trajectory_time > 0.0))
    throw usage_error("must be positive", "ArmControllerOptions.trajectory_time");
  if (!(damping > 0.0)) throw usage_error("must be positive", "ArmControllerOptions.damping");
  if (max_iterations < 1) throw usage_error("must be >= 1", "ArmControllerOptions.max_iterations");
  if (!(max_step > 0.0)) throw usage_error("must be positive", "ArmControllerOptions.max_step");
  if (!(position_tolerance > 0.0))
    throw usage_error("must be positive", "ArmControllerOptions.position_tolerance");
  if (!(orientation_tolerance > 0.0))
    throw usage_error("must be positive", "ArmControllerOptions.orientation_tolerance");
  if (!(orientation_weight > 0.0))
    throw usage_error("must be positive", "ArmControllerOptions.orientation_weight");
}

ArmController::ArmController(const mjModel& model, const Robot& robot, Side side,
                             ArmControllerOptions options)
    : model_(&model), robot_(&robot), side_(side), options_(options), scratch_(make_data(model)) {
  options_.check();
  if (options_.use_torso)
    for (const auto& j : robot.group("torso")) chain_.push_back(j);
  for (const auto& j : robot.group(side == Side::left ? "left_arm" : "right_arm"))
    chain_.push_back(j);
  for (const auto& j : chain_) dofs_.push_back(robot.dof_address(j));
}

ReachResult ArmController::solve_from(const std::vector<double>& start,
                                      const Eigen::Vector3d& position,
                                      const std::optional<Eigen::Matrix3d>& orientation) {
  const int n = static_cast<int>(chain_.size());
  const int rows = orientation ? 6 : 3;
  const int site = robot_->hand_site(side_);
  std::vector<double> q = start;
  Eigen::MatrixXd jac_p(3, model_->nv), jac_r(3, model_->nv);
  Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jp(3, model_->nv),
      jr(3, model_->nv);
  ReachResult result;
  result.joints = chain_;
  auto evaluate = [&](Eigen::VectorXd& e, Eigen::Matrix3d& rotation) {
    for (int k = 0; k < n; ++k) scratch_->qpos[robot_->qpos_address(chain_[k])] = q[k];
    mj_kinematics(model_, scratch_.get());
    mj_comPos(model_, scratch_.get());
    const Eigen::Vector3d p(scratch_->site_xpos[3 * site], scratch_->site_xpos[3 * site + 1],
                            scratch_->site_xpos[3 * site + 2]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rotation(i, j) = scratch_->site_xmat[9 * site + 3 * i + j];
    e.resize(rows);
    e.head<3>() = position - p;
    if (orientation)
      e.tail<3>() = options_.orientation_weight * orientation_error(*orientation, rotation);
  };
  Eigen::VectorXd e;
  Eigen::Matrix3d rotation;
  for (int it = 0; it < options_.max_iterations; ++it) {
    evaluate(e, rotation);
    const bool position_ok = e.head<3>().norm() < options_.position_tolerance * 0.25;
    const bool orientation_ok = !orientation || e.tail<3>().norm() / options_.orientation_weight <
                                                    options_.orientation_tolerance * 0.25;
    if (position_ok && orientation_ok) break;
    mj_jacSite(model_, scratch_.get(), jp.data(), jr.data(), site);
    Eigen::MatrixXd j(rows, n);
    for (int k = 0; k < n; ++k) {
      j.block<3, 1>(0, k) = jp.col(dofs_[k]);
      if (orientation) j.block<3, 1>(3, k) = options_.orientation_weight * jr.col(dofs_[k]);
      // Freeze a joint on its limit when the step would push it further out.
      const double lo = robot_->lower_limit(chain_[k]), hi = robot_->upper_limit(chain_[k]);
      const double g = j.col(k).dot(e);
      if ((q[k] <= lo + 1e-6 && g < 0.0) || (q[k] >= hi - 1e-6 && g > 0.0)) j.col(k).setZero();
    }
    const double l2 = options_.damping * options_.damping;
    const Eigen::MatrixXd a = j * j.transpose() + l2 * Eigen::MatrixXd::Identity(rows, rows);
    Eigen::VectorXd dq = j.transpose() * a.ldlt().solve(e);
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > options_.max_step) dq *= options_.max_step / biggest;
    for (int k = 0; k < n; ++k) q[k] = robot_->clamp_to_limits(chain_[k], q[k] + dq[k]);
  }
  evaluate(e, rotation);
  result.position_residual = e.head<3>().norm();
  result.orientation_residual =
      orientation ? Eigen::AngleAxisd(*orientation * rotation.transpose()).angle() : 0.0;
  result.solution = q;
  const bool ok = result.position_residual <= options_.position_tolerance &&
                  (!orientation || result.orientation_residual <= options_.orientation_tolerance);
  result.status = ok ? ReachStatus::reached : ReachStatus::unreachable;
  return result;
}

ReachResult ArmController::solve(const mjData& data, const Eigen::Vector3d& position,
                                 const std::optional<Eigen::Matrix3d>& orientation) {
  std::copy(data.qpos, data.qpos + model_->nq, scratch_->qpos);
  std::vector<double> current;
  for (const auto& j : chain_) current.push_back(robot_->position(data, j));
  // Starting postures: the current one, then deterministic spreads inside the limits.
  std::vector<std::vector<double>> starts = {current};
  for (double f : {0.5, 0.3, 0.7}) {
    std::vector<double> s;
    for (const auto& j : chain_) {
      const double lo = robot_->lower_limit(j), hi = robot_->upper_limit(j);
      s.push_back(lo + f * (hi - lo));
    }
    starts.push_back(s);
  }
  ReachResult best;
  double best_cost = INFINITY;
  for (const auto& start : starts) {
    ReachResult r = solve_from(start, position, orientation);
    const double cost = r.position_residual + options_.orientation_weight * r.orientation_residual;
    if (cost < best_cost) {
      best_cost = cost;
      best = r;
    }
    if (best.status == ReachStatus::reached) break;
  }
  return best;
}

ReachResult ArmController::reach(const mjData& data, const Eigen::Vector3d& position,
                                 const std::optional<Eigen::Matrix3d>& orientation, double t) {
  ReachResult result = solve(data, position, orientation);
  start_.clear();
  for (const auto& j : chain_) start_.push_back(robot_->target(data, j));
  goal_ = result.solution;
  t0_ = t;
  active_ = true;
  return result;
}

void ArmController::update(const mjModel& model, mjData& data, double t) {
  (void)model;
  if (!active_) return;
  const double s = minimum_jerk(t - t0_, options_.trajectory_time);
  for (size_t k = 0; k < chain_.size(); ++k)
    robot_->set_target(data, chain_[k], start_[k] + (goal_[k] - start_[k]) * s);
}

bool ArmController::motion_done(double t) const {
  return !active_ || t - t0_ >= options_.trajectory_time;
}

}  // namespace icub::sim
