// World::set_eyes_fixating: damped Gauss-Newton on the head and eye joints, with a numerical
// Jacobian from MuJoCo's forward kinematics, so it holds for any URDF with the official names.
#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "common/error.hpp"
#include "sim/model/robot_fragment.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

constexpr std::array<const char*, 5> kJoints = {"neck_pitch", "neck_yaw", "eyes_tilt", "l_eye_pan",
                                                "r_eye_pan"};
constexpr double kEyeTiltWeight = 0.05;  // small: the neck pitches first, the eyes do the rest
constexpr double kVersionWeight = 0.2;   // the neck yaws first; the eyes converge symmetrically
constexpr int kResiduals = 6;

// Angles of `target` off the optical axis of camera `camera`: horizontal and vertical.
Eigen::Vector2d off_axis(const mjModel& m, const mjData& d, int camera,
                         const Eigen::Vector3d& target) {
  const Eigen::Vector3d position(d.cam_xpos + 3 * camera);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rotation(d.cam_xmat +
                                                                                9 * camera);
  const Eigen::Vector3d p = rotation.transpose() * (target - position);  // x right, y up, z back
  (void)m;
  return {std::atan2(p.x(), -p.z()), std::atan2(p.y(), -p.z())};
}

}  // namespace

double World::set_eyes_fixating(const Eigen::Vector3d& target) {
  const mjModel& m = *model_;
  mjData& d = *data_;
  const int left = mj_name2id(&m, mjOBJ_CAMERA, kLeftEyeCamera);
  const int right = mj_name2id(&m, mjOBJ_CAMERA, kRightEyeCamera);
  if (left < 0 || right < 0)
    throw Error("the world has no eye cameras to fixate with").field("camera");
  std::array<int, kJoints.size()> qpos{};
  std::array<std::pair<double, double>, kJoints.size()> limits{};
  for (size_t j = 0; j < kJoints.size(); ++j) {
    const int id = joint_id(kJoints[j]);
    qpos[j] = m.jnt_qposadr[id];
    limits[j] = m.jnt_limited[id] ? std::make_pair(m.jnt_range[2 * id], m.jnt_range[2 * id + 1])
                                  : std::make_pair(-M_PI, M_PI);
  }
  using Vector = Eigen::Matrix<double, kJoints.size(), 1>;
  auto residual = [&](const Vector& q) {
    for (size_t j = 0; j < kJoints.size(); ++j) d.qpos[qpos[j]] = q[j];
    mj_kinematics(&m, &d);
    mj_camlight(&m, &d);
    Eigen::Matrix<double, kResiduals, 1> r;
    r << off_axis(m, d, left, target), off_axis(m, d, right, target), kEyeTiltWeight * q[2],
        kVersionWeight * 0.5 * (q[3] + q[4]);
    return r;
  };
  Vector q;
  for (size_t j = 0; j < kJoints.size(); ++j) q[j] = d.qpos[qpos[j]];
  for (int iteration = 0; iteration < 30; ++iteration) {
    const auto r = residual(q);
    Eigen::Matrix<double, kResiduals, kJoints.size()> jacobian;
    for (size_t j = 0; j < kJoints.size(); ++j) {
      Vector probe = q;
      probe[j] += 1e-5;
      jacobian.col(j) = (residual(probe) - r) / 1e-5;
    }
    // Active set: a joint at a limit that the step pushes further is held, the others move.
    std::array<bool, kJoints.size()> held{};
    Vector step = Vector::Zero();
    for (int pass = 0; pass <= static_cast<int>(kJoints.size()); ++pass) {
      auto free_jacobian = jacobian;
      for (size_t j = 0; j < kJoints.size(); ++j) {
        if (held[j]) free_jacobian.col(j).setZero();
      }
      const Eigen::Matrix<double, kJoints.size(), kJoints.size()> normal =
          free_jacobian.transpose() * free_jacobian +
          1e-6 * Eigen::Matrix<double, kJoints.size(), kJoints.size()>::Identity();
      step = normal.ldlt().solve(-free_jacobian.transpose() * r);
      bool changed = false;
      for (size_t j = 0; j < kJoints.size(); ++j) {
        const bool pushes_out =
            (q[j] + step[j] < limits[j].first && q[j] <= limits[j].first + 1e-9) ||
            (q[j] + step[j] > limits[j].second && q[j] >= limits[j].second - 1e-9);
        if (!held[j] && pushes_out) held[j] = changed = true;
      }
      if (!changed) break;
    }
    for (size_t j = 0; j < kJoints.size(); ++j) {
      q[j] = std::clamp(q[j] + step[j], limits[j].first, limits[j].second);
    }
    if (step.norm() < 1e-10) break;
  }
  const auto r = residual(q);
  for (size_t j = 0; j < kJoints.size(); ++j) set_joint_position(kJoints[j], q[j]);
  mj_forward(&m, &d);
  return std::max(r.head<2>().norm(), r.segment<2>(2).norm());
}

}  // namespace icub::sim
