// Human-mode exploration sessions: the demonstrator moves an object in front of the robot, the
// motion detector finds it and the gaze follows the detected box. Checks the detector's quality
// figure (detector box IoU ≥ 0.5 with the true box on the frames where the object is seen),
// that the gaze keeps the object near the image centre, determinism, the Frame contents, the
// transformations mode and option errors. Sessions are short (a few simulated seconds, 320×240).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/error.hpp"
#include "sim/exploration/exploration_session.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {
namespace {

HumanSessionOptions short_session(const std::string& object, std::uint64_t seed, double seconds) {
  HumanSessionOptions options;
  options.common.object = object;
  options.common.seed = seed;
  options.common.duration_s = seconds;
  options.common.day.clutter_objects =
      0;  // keeps the scene build short; clutter is tested elsewhere
  return options;
}

struct SessionRun {
  std::vector<Frame> frames;
  double seconds = 0.0;  // wall time of the next_frame calls
};

SessionRun run(const HumanSessionOptions& options) {
  std::unique_ptr<ExplorationSession> session = make_human_session(options);
  SessionRun result;
  const auto start = std::chrono::steady_clock::now();
  while (!session->done()) result.frames.push_back(session->next_frame());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// Three objects of different shapes and sizes, 6 s each (120 frames at 20 frames/s), in the
// given scene ("" = the plain room); `target`: the share of frames with IoU ≥ 0.5.
void expect_detector_box_overlaps_and_gaze_centres(const std::string& scene, double target) {
  int seen = 0, good = 0, centred = 0, frames = 0;
  double seconds = 0.0;
  std::vector<double> ious;
  for (const char* object : {"mug_1", "bottle_2", "box_1"}) {
    HumanSessionOptions options = short_session(object, 3, 6.0);
    options.common.scene_path = scene;
    const SessionRun r = run(options);
    seconds += r.seconds;
    frames += static_cast<int>(r.frames.size());
    for (const Frame& f : r.frames) {
      if (!f.box_true) continue;
      ++seen;
      ious.push_back(f.iou);
      if (f.iou >= 0.5) ++good;
      const cv::Point2d c = f.box_true->centre();
      if (std::abs(c.x - 160.0) < 80.0 && std::abs(c.y - 120.0) < 60.0) ++centred;
    }
  }
  ASSERT_FALSE(ious.empty());
  std::sort(ious.begin(), ious.end());
  auto quantile = [&](double q) { return ious[static_cast<size_t>(q * (ious.size() - 1))]; };
  std::printf(
      "[ human ] %d frames, object seen on %d, IoU >= 0.5 on %.1f%%, IoU quantiles "
      "10/25/50/75/90%%: %.2f %.2f %.2f %.2f %.2f; true box centre in the middle half "
      "of the image on %.1f%%; %.1f frames/s (simulate, render, detect, crop)\n",
      frames, seen, 100.0 * good / seen, quantile(0.1), quantile(0.25), quantile(0.5),
      quantile(0.75), quantile(0.9), 100.0 * centred / seen, frames / seconds);
  EXPECT_GT(seen, frames * 9 / 10);  // the gaze keeps the object in view
  // The target: IoU >= 0.5 on >= 80% of the frames where the object is seen
  // (docs/tuning.md#human-mode-detector).
  EXPECT_GE(static_cast<double>(good) / seen, target);
  EXPECT_GE(quantile(0.5), target - 0.1);
  EXPECT_GE(quantile(0.25), target - 0.3);
  EXPECT_GE(static_cast<double>(centred) / seen, 0.8);
}

TEST(HumanSession, DetectorBoxOverlapsTheTrueBoxAndTheGazeKeepsTheObjectCentred) {
  expect_detector_box_overlaps_and_gaze_centres("", 0.8);
}

// The lab's cluttered furniture, posters and screens, and its three people, one walking past
// behind the demonstrator: the same 80% (docs/exploration.md#the-motion-cues-box).
TEST(HumanSession, DetectorBoxOverlapsTheTrueBoxInTheLab) {
  expect_detector_box_overlaps_and_gaze_centres(lab_scene_path(), 0.8);
}

TEST(HumanSession, SameOptionsGiveIdenticalFramesAndFramesAreComplete) {
  HumanSessionOptions options = short_session("banana_1", 9, 0.5);
  options.common.outputs.segmentation_image = true;
  options.common.outputs.depth = true;
  const SessionRun a = run(options), b = run(options);
  ASSERT_EQ(a.frames.size(), 10u);
  ASSERT_EQ(b.frames.size(), a.frames.size());
  const ObjectSpec& spec = ObjectCatalogue::builtin().get("banana_1");
  bool detected = false;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    const Frame& f = a.frames[i];
    const Frame& g = b.frames[i];
    EXPECT_EQ(cv::norm(f.rgb, g.rgb, cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_EQ(f.box_detected, g.box_detected) << "frame " << i;
    EXPECT_EQ(f.box_true, g.box_true) << "frame " << i;
    EXPECT_EQ(f.index, static_cast<int>(i));
    EXPECT_NEAR(f.t, i / 20.0, 1e-9);
    EXPECT_EQ(f.mode, ExplorationMode::human);
    EXPECT_EQ(f.object, "banana_1");
    EXPECT_EQ(f.category, spec.category);
    EXPECT_EQ(f.instance, std::to_string(spec.instance));
    EXPECT_EQ(f.rgb.size(), cv::Size(320, 240));
    EXPECT_EQ(f.depth.type(), CV_32F);
    ASSERT_EQ(f.segmentation.type(), CV_32S);
    EXPECT_TRUE(f.right_rgb.empty());
    EXPECT_TRUE(f.joints.count("neck_pitch") && f.joints.count("l_eye_pan"));
    EXPECT_GT(f.K(0, 0), 100.0);
    // The true box is the object's segmentation; its centre projects inside it.
    ASSERT_TRUE(f.box_true.has_value()) << "frame " << i;
    EXPECT_EQ(f.segmentation.at<int>(static_cast<int>(f.box_true->centre().y),
                                     static_cast<int>(f.box_true->centre().x)) != 0,
              true);
    EXPECT_GT(f.visible_fraction, 0.5);
    EXPECT_LE(f.visible_fraction, 1.0);
    if (f.box_detected) {
      detected = true;
      EXPECT_EQ(f.crop.size(), cv::Size(80, 80));
    } else {
      EXPECT_TRUE(f.crop.empty());
      EXPECT_EQ(f.iou, 0.0);
    }
  }
  EXPECT_FALSE(a.frames[0].box_detected.has_value());  // the detector needs a few frames
  EXPECT_TRUE(detected);
  // Another seed is another trajectory.
  const SessionRun c = run(short_session("banana_1", 10, 0.5));
  EXPECT_GT(cv::norm(a.frames.back().rgb, c.frames.back().rgb, cv::NORM_L1), 0.0);
}

TEST(HumanSession, TransformationSequenceStaysInFrontOfTheLeftEyeWithBothEyes) {
  HumanSessionOptions options = short_session("duck_1", 4, 1.0);
  options.transformation = Transformation::rot2d;
  options.common.outputs.right_eye = true;
  const SessionRun r = run(options);
  ASSERT_EQ(r.frames.size(), 20u);
  for (const Frame& f : r.frames) {
    ASSERT_TRUE(f.box_true.has_value()) << "frame " << f.index;
    // ROT2D keeps the object's centre on the optical axis of the left eye at the start.
    ASSERT_TRUE(f.object_centre_px) << "frame " << f.index;
    EXPECT_NEAR(f.object_centre_px->x, 160.0, 40.0) << "frame " << f.index;
    EXPECT_NEAR(f.object_centre_px->y, 120.0, 40.0) << "frame " << f.index;
    EXPECT_EQ(f.right_rgb.size(), cv::Size(320, 240));
    EXPECT_GT(cv::norm(f.rgb, f.right_rgb, cv::NORM_L1), 0.0);  // two viewpoints
  }
}

}  // namespace
}  // namespace icub::sim
