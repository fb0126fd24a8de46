#include "sim/exploration/held_object_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace icub::sim {

std::array<Eigen::Vector3d, 8> bounding_box_corners(const Eigen::Vector3d& size) {
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 8; ++k) {
    corners[k] = Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * size.x(), (k & 2 ? 0.5 : -0.5) * size.y(),
                                 k & 4 ? size.z() : 0.0);
  }
  return corners;
}

std::optional<perception::ImageBox> held_object_box(const Eigen::Isometry3d& world_from_object,
                                                    const Eigen::Vector3d& size,
                                                    const Eigen::Matrix3d& K,
                                                    const Eigen::Isometry3d& world_from_camera,
                                                    cv::Size image_size,
                                                    cv::Point2d calibration_offset) {
  const Eigen::Isometry3d camera_from_object = world_from_camera.inverse() * world_from_object;
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0;
  double u1 = -u0, v1 = -u0;
  for (const Eigen::Vector3d& corner : bounding_box_corners(size)) {
    const Eigen::Vector3d p = K * (camera_from_object * corner);
    if (!(p.z() > 1e-6)) return std::nullopt;  // a corner at or behind the optical centre
    const double u = p.x() / p.z() + calibration_offset.x;
    const double v = p.y() / p.z() + calibration_offset.y;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  u0 = std::max(u0, 0.0);
  v0 = std::max(v0, 0.0);
  u1 = std::min(u1, static_cast<double>(image_size.width));
  v1 = std::min(v1, static_cast<double>(image_size.height));
  if (u1 <= u0 || v1 <= v0) return std::nullopt;  // entirely outside the image
  return perception::ImageBox{u0, v0, u1 - u0, v1 - v0};
}

cv::Point2d calibration_offset(double sigma_px, std::uint64_t seed) {
  if (!(sigma_px > 0.0)) return {0.0, 0.0};
  // std::normal_distribution's algorithm is implementation-defined; Box–Muller on mt19937_64's
  // exactly specified stream keeps the offset the same with any standard library.
  std::mt19937_64 engine(seed);
  const double scale = 1.0 / 18446744073709551616.0;  // 2^-64
  const double a = (static_cast<double>(engine()) + 0.5) * scale;
  const double b = static_cast<double>(engine()) * scale;
  const double radius = sigma_px * std::sqrt(-2.0 * std::log(a));
  return {radius * std::cos(2.0 * M_PI * b), radius * std::sin(2.0 * M_PI * b)};
}

}  // namespace icub::sim
