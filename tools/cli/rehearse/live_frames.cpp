#include "cli/rehearse/live_frames.hpp"

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "sim/model/scene_spec.hpp"

namespace icub::cli {
namespace {

std::vector<unsigned char> jpeg(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, 80});
  return bytes;
}

}  // namespace

sim::LookAtCamera Orbit::camera() const {
  const double az = azimuth * M_PI / 180, el = elevation * M_PI / 180;
  sim::LookAtCamera look;
  look.target = target;
  look.position = target + distance * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                      std::cos(el) * std::sin(az), std::sin(el));
  return look;
}

Orbit orbit_of(const std::string& scene_path) {
  const sim::SceneSpec scene =
      sim::load_scene_spec(scene_path.empty() ? sim::default_scene_path() : scene_path);
  Orbit orbit;
  orbit.target = {scene.table.position.x(), scene.table.position.y(), scene.table.height};
  return orbit;
}

LiveFrame live_frame(scenarios::Rehearsal& rehearsal, const Orbit& orbit, bool free_camera) {
  const auto images =
      rehearsal.live_images(free_camera ? std::optional(orbit.camera()) : std::nullopt);
  LiveFrame frame;
  frame.time = images.time;
  frame.pictures = {{'L', jpeg(images.left)}, {'R', jpeg(images.right)}};
  if (!images.free.empty()) frame.pictures.push_back({'F', jpeg(images.free)});
  return frame;
}

}  // namespace icub::cli
