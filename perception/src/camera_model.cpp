#include "perception/camera_model.hpp"

#include <cmath>

#include "common/error.hpp"

namespace icub::perception {

Eigen::Matrix3d CameraIntrinsics::matrix() const {
  Eigen::Matrix3d k;
  k << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return k;
}

CameraIntrinsics intrinsics_from_fovy(double fovy_degrees, int width, int height) {
  if (width <= 0 || height <= 0)
    throw usage_error("image size must be positive", "CameraIntrinsics.width/height");
  if (!(fovy_degrees > 0.0 && fovy_degrees < 180.0))
    throw usage_error("fovy must be in (0, 180) degrees", "camera fovy");
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = height / (2.0 * std::tan(fovy_degrees * M_PI / 360.0));
  k.fx = k.fy;
  k.cx = width / 2.0;
  k.cy = height / 2.0;
  return k;
}

std::optional<Eigen::Vector2d> project(const CameraIntrinsics& k, const CameraPose& pose,
                                       const Eigen::Vector3d& world_point) {
  const Eigen::Vector3d c = pose.rotation.transpose() * (world_point - pose.position);
  if (!(c.z() < 0.0)) return std::nullopt;
  const double depth = -c.z();
  return Eigen::Vector2d(k.cx + k.fx * c.x() / depth, k.cy - k.fy * c.y() / depth);
}

Eigen::Vector3d back_project(const CameraIntrinsics& k, const CameraPose& pose,
                             const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d c((pixel.x() - k.cx) / k.fx, -(pixel.y() - k.cy) / k.fy, -1.0);
  return (pose.rotation * c).normalized();
}

}  // namespace icub::perception
