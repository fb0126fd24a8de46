// EyeCameras — the state one session's two eye cameras carry from frame to frame: each eye's
// sensor (auto exposure, white balance, its own noise generator, sim/camera/camera_sensor.hpp)
// and what the world looked like at the previous frame (its kinematic state and each eye's view
// of the shown object), from which the next exposure's motion blur is rendered
// (sim/camera/motion_blur.hpp).
//
// A session keeps one EyeCameras and hands it to every capture_frame
// (sim/exploration/frame_capture.hpp), which starts it on the first frame from the day and the
// frame seed: same seeds → same images, and the left and right eyes' noise independent.
//
//   EyeCameras cameras;                      // a member of the session
//   request.cameras = &cameras;              // in every FrameCaptureRequest
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/camera/camera_sensor.hpp"
#include "sim/camera/motion_blur.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {

class EyeCameras {
 public:
  static constexpr int kEyes = 2;  // 0 left, 1 right

  bool started() const { return !sensors_.empty(); }
  // Both eyes' sensors, the white balance starting at (red_gain, blue_gain), the noise of eye e
  // seeded from (seed, e).
  void start(const CameraSensorParameters& parameters, std::uint64_t seed, double red_gain,
             double blue_gain, const MotionBlurOptions& motion_blur = {});
  CameraSensor& sensor(int eye);
  const CameraSensor& sensor(int eye) const;

  // One eye's image of this frame: the exposure's light (`current` is the eye's render at the
  // world's current state, `now` its view of the shown object), motion-blurred from the
  // previous frame when the image moved, through the eye's sensor. The first frame settles the
  // auto exposure first. `frame_interval_s`: time since the previous frame (or the nominal one).
  // `motion_blur` false: the current render alone (an image only measured, never kept).
  cv::Mat expose(int eye, World& world, CameraRenderer& renderer, const std::string& camera,
                 const CameraImage& current, const ViewSample& now, double frame_interval_s,
                 bool motion_blur = true);
  // Remembers the world's state and the eyes' views (those exposed this frame) for the next
  // frame's motion blur. Call once per frame, after the eyes.
  void finish_frame(const World& world);

  double previous_time() const { return previous_ ? previous_->state.time : 0.0; }
  bool has_previous() const { return previous_.has_value(); }
  int last_renders(int eye) const { return renders_.at(eye); }  // RGB renders of the last frame

 private:
  struct Previous {
    KinematicState state;
    std::array<std::optional<ViewSample>, kEyes> views;
  };
  std::vector<CameraSensor> sensors_;
  MotionBlurOptions motion_blur_;
  std::optional<Previous> previous_;
  std::array<std::optional<ViewSample>, kEyes> views_;  // this frame's, until finish_frame
  std::array<int, kEyes> renders_{};
};

}  // namespace icub::sim
