#include "sim/exploration/hand_crop_box.hpp"

#include <cmath>
#include <random>

namespace icub::sim {

std::optional<perception::ImageBox> hand_crop_box(const Eigen::Vector3d& hand,
                                                  const Eigen::Matrix3d& K,
                                                  const Eigen::Isometry3d& world_from_camera,
                                                  cv::Size image_size, int side,
                                                  cv::Point2d calibration_offset) {
  const Eigen::Vector3d p = K * (world_from_camera.inverse() * hand);
  if (!(p.z() > 1e-6)) return std::nullopt;
  const double u = p.x() / p.z() + calibration_offset.x;
  const double v = p.y() / p.z() + calibration_offset.y;
  if (!(u >= 0.0 && v >= 0.0 && u < image_size.width && v < image_size.height)) return std::nullopt;
  return perception::ImageBox{u - 0.5 * side, v - 0.5 * side, double(side), double(side)};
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
