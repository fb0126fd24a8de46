// Acquisition days — the variation setting of one iCubWorld-style acquisition day (lighting,
// background, clutter, object look, camera noise/blur/exposure), applied to the scene spec and
// to each captured image: same day seed → same look.
//
//   AcquisitionDay day;  day.index = 2;  day.seed = 7;
//   SceneSpec scene = apply_day(load_scene_spec(path), day);
//   apply_camera_effects(frame_bgr, day, frame_seed);
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "sim/model/scene_spec.hpp"

namespace icub::sim {

// One acquisition day: the variation setting shared by every sequence of that day.
struct AcquisitionDay {
  int index = 1;                         // day number (1-based), stored in the manifest
  std::uint64_t seed = 1;                // seeds every choice below that is not given explicitly
  double light_intensity_jitter = 0.25;  // relative, ±
  double light_colour_jitter = 0.08;     // per channel, ±
  double light_direction_jitter = 0.4;   // rad, ±
  double background_colour_jitter = 0.15;
  int clutter_objects = 2;          // structured clutter on the table behind the scene
  bool object_day_look = true;      // objects get the day's texture variation (object_fragment.hpp)
  double camera_noise_sigma = 2.0;  // grey levels, Gaussian sensor noise (0: none)
  double camera_blur_sigma = 0.0;   // px (0: none)
  double exposure_gain_jitter = 0.1;  // relative, ±
  // A directory of the user's photos, hung as the lab's posters (sim/lab/lab_photos.hpp); empty:
  // the scene's own (procedural) posters.
  std::string backgrounds{};
  void check() const;
};

// Applies the day's scene variations (lights, colours, clutter, object look) to a scene spec.
SceneSpec apply_day(SceneSpec scene, const AcquisitionDay& day);
// Applies the day's camera effects (exposure, blur, noise) to a BGR frame, seeded per frame.
void apply_camera_effects(cv::Mat& bgr, const AcquisitionDay& day, std::uint64_t frame_seed);

}  // namespace icub::sim
