// The two eye cameras' frame-to-frame state (sim/camera/eye_cameras.hpp).
#include "sim/camera/eye_cameras.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace icub::sim {
namespace {

std::uint64_t eye_seed(std::uint64_t seed, int eye) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(eye + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

void EyeCameras::start(const CameraSensorParameters& parameters, std::uint64_t seed,
                       double red_gain, double blue_gain, const MotionBlurOptions& motion_blur) {
  motion_blur.check();
  sensors_.clear();
  for (int eye = 0; eye < kEyes; ++eye)
    sensors_.emplace_back(parameters, eye_seed(seed, eye), red_gain, blue_gain);
  motion_blur_ = motion_blur;
  previous_.reset();
  views_ = {};
  renders_ = {};
}

CameraSensor& EyeCameras::sensor(int eye) {
  if (!started()) throw Error("the eye cameras are not started").field("EyeCameras");
  return sensors_.at(eye);
}

const CameraSensor& EyeCameras::sensor(int eye) const {
  if (!started()) throw Error("the eye cameras are not started").field("EyeCameras");
  return sensors_.at(eye);
}

cv::Mat EyeCameras::expose(int eye, World& world, CameraRenderer& renderer,
                           const std::string& camera, const CameraImage& current,
                           const ViewSample& now, double frame_interval_s, bool motion_blur) {
  CameraSensor& eye_sensor = sensor(eye);
  const double focal = current.K(0, 0);
  cv::Mat light = CameraSensor::linear_from_render(current.rgb);
  if (eye_sensor.frames() == 0) eye_sensor.settle_exposure(light, focal, frame_interval_s);
  int renders = 1;
  if (motion_blur && previous_ && previous_->views.at(eye)) {
    const double fraction = std::min(1.0, eye_sensor.shutter_s() / frame_interval_s);
    const double moved = fraction * image_motion_px(*previous_->views[eye], now, focal);
    renders = subframe_count(moved, motion_blur_);
    if (renders > 1)
      light = render_exposure(world, renderer, camera, light, previous_->state, fraction, renders);
  }
  renders_.at(eye) = renders;
  views_.at(eye) = now;
  return eye_sensor.capture(light, focal, frame_interval_s);
}

void EyeCameras::finish_frame(const World& world) {
  previous_ = Previous{world.kinematic_state(), views_};
  views_ = {};
}

}  // namespace icub::sim
