// Motion blur from sub-frames (sim/camera/motion_blur.hpp).
#include "sim/camera/motion_blur.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "sim/camera/camera_sensor.hpp"

namespace icub::sim {
namespace {

// The object's image position (px from the principal point, per unit focal length), or nothing
// if it is not in front of the camera.
bool project(const ViewSample& view, Eigen::Vector2d& normalised, double& depth) {
  const Eigen::Vector3d p = view.world_from_camera.inverse() * view.object_centre;
  if (p.z() <= 1e-3) return false;
  normalised = p.head<2>() / p.z();
  depth = p.z();
  return true;
}

Eigen::Quaterniond quaternion_at(const std::vector<double>& q, size_t at) {
  return Eigen::Quaterniond(q[at], q[at + 1], q[at + 2], q[at + 3]).normalized();
}

void write_quaternion(std::vector<double>& q, size_t at, const Eigen::Quaterniond& value) {
  q[at] = value.w();
  q[at + 1] = value.x();
  q[at + 2] = value.y();
  q[at + 3] = value.z();
}

Eigen::Quaterniond slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double s) {
  return a.slerp(s, b).normalized();
}

}  // namespace

void MotionBlurOptions::check() const {
  if (!(single_render_below_px >= 0.0 && single_render_below_px <= 100.0))
    throw usage_error("must lie in [0, 100] px", "MotionBlurOptions.single_render_below_px");
  if (!(subframe_spacing_px > 0.0 && subframe_spacing_px <= 100.0))
    throw usage_error("must lie in (0, 100] px", "MotionBlurOptions.subframe_spacing_px");
  if (max_subframes < 1 || max_subframes > 64)
    throw usage_error("must lie in [1, 64]", "MotionBlurOptions.max_subframes");
}

Eigen::Isometry3d camera_pose(const World& world, const std::string& camera) {
  const int id = mj_name2id(&world.model(), mjOBJ_CAMERA, camera.c_str());
  if (id < 0) throw Error("no camera named '" + camera + "'").field("camera");
  const mjData& d = world.data();
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> mj(d.cam_xmat + 9 * id);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // MuJoCo cameras look along −z with +y up; OpenCV's axes are x right, y down, z forward.
  pose.linear() = mj * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  pose.translation() = Eigen::Vector3d(d.cam_xpos + 3 * id);
  return pose;
}

double image_motion_px(const ViewSample& before, const ViewSample& now, double focal_px) {
  const Eigen::AngleAxisd turn(Eigen::Quaterniond(before.world_from_camera.linear().transpose() *
                                                  now.world_from_camera.linear()));
  double motion = focal_px * std::abs(turn.angle());  // the background, far away
  Eigen::Vector2d a, b;
  double depth_a = 0.0, depth_b = 0.0;
  if (project(before, a, depth_a) && project(now, b, depth_b)) {
    const double spin = before.object_rotation.angularDistance(now.object_rotation);
    const double depth = std::min(depth_a, depth_b);
    const double object = focal_px * ((b - a).norm() + spin * now.object_radius / depth);
    motion = std::max(motion, object);
  }
  return motion;
}

int subframe_count(double motion_px, const MotionBlurOptions& options) {
  if (!(motion_px >= options.single_render_below_px)) return 1;  // also NaN
  const double gaps = std::ceil(motion_px / options.subframe_spacing_px);
  return static_cast<int>(std::clamp(gaps + 1.0, 2.0, double(options.max_subframes)));
}

KinematicState interpolate_state(const mjModel& m, const KinematicState& a, const KinematicState& b,
                                 double s) {
  if (a.qpos.size() != b.qpos.size() || a.qpos.size() != static_cast<size_t>(m.nq) ||
      a.mocap_pos.size() != b.mocap_pos.size() || a.mocap_quat.size() != b.mocap_quat.size() ||
      a.mocap_quat.size() != static_cast<size_t>(4 * m.nmocap))
    throw Error("the kinematic states do not fit the model").field("KinematicState");
  KinematicState out = b;
  out.time = a.time + s * (b.time - a.time);
  for (size_t i = 0; i < out.qpos.size(); ++i)
    out.qpos[i] = a.qpos[i] + s * (b.qpos[i] - a.qpos[i]);
  for (int j = 0; j < m.njnt; ++j) {
    const size_t at = static_cast<size_t>(m.jnt_qposadr[j]);
    if (m.jnt_type[j] == mjJNT_FREE)
      write_quaternion(out.qpos, at + 3,
                       slerp(quaternion_at(a.qpos, at + 3), quaternion_at(b.qpos, at + 3), s));
    else if (m.jnt_type[j] == mjJNT_BALL)
      write_quaternion(out.qpos, at,
                       slerp(quaternion_at(a.qpos, at), quaternion_at(b.qpos, at), s));
  }
  for (size_t i = 0; i < out.mocap_pos.size(); ++i)
    out.mocap_pos[i] = a.mocap_pos[i] + s * (b.mocap_pos[i] - a.mocap_pos[i]);
  for (size_t at = 0; at < out.mocap_quat.size(); at += 4)
    write_quaternion(out.mocap_quat, at,
                     slerp(quaternion_at(a.mocap_quat, at), quaternion_at(b.mocap_quat, at), s));
  return out;
}

cv::Mat render_exposure(World& world, CameraRenderer& renderer, const std::string& camera,
                        const cv::Mat& current_light, const KinematicState& previous,
                        double fraction, int subframes) {
  if (current_light.type() != CV_32FC3)
    throw Error("the current light must be CV_32FC3").field("current_light");
  if (subframes <= 1) return current_light;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const KinematicState current = world.kinematic_state();
  RenderRequest request;
  request.width = current_light.cols;
  request.height = current_light.rows;
  cv::Mat sum = current_light.clone();
  try {
    for (int k = 1; k < subframes; ++k) {
      const double s = 1.0 - fraction * double(k) / double(subframes - 1);
      world.set_kinematic_state(interpolate_state(world.model(), previous, current, s));
      sum += CameraSensor::linear_from_render(renderer.render(camera, request).rgb);
    }
  } catch (...) {
    world.set_kinematic_state(current);
    throw;
  }
  world.set_kinematic_state(current);
  return sum / double(subframes);
}

}  // namespace icub::sim
