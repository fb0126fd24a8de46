// The motion detector's depth gate on a synthetic scene seen by a still camera: a held object
// with an arm reaching back from it, and a larger person walking past further away. Without
// depth the box is the largest mover's (the walker, or the object with the whole arm); with the
// depth map the box is the object and the arm's first few centimetres.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "common/error.hpp"
#include "perception/motion_detector.hpp"

namespace icub::perception {
namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr double kFar = 3.0, kObject = 0.5, kElbow = 0.9, kWalker = 2.5;

cv::Mat noise_texture(cv::Size size, unsigned seed) {
  cv::RNG rng(seed);
  cv::Mat coarse(size.height / 8 + 1, size.width / 8 + 1, CV_8UC3);
  rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
  cv::Mat image;
  cv::resize(coarse, image, size, 0, 0, cv::INTER_CUBIC);
  return image;
}

struct Scene {
  cv::Mat image, depth;
  ImageBox object;
};

// Frame t: the object (40×40) circles the image centre; the arm (20 px wide, 70 px long) hangs
// below it, its depth growing from the object's to the elbow's; the walker (60×120) crosses the
// view at 3 px per frame.
Scene scene(int t, bool walker) {
  static const cv::Mat background = noise_texture({kWidth, kHeight}, 3);
  static const cv::Mat object_texture = noise_texture({40, 40}, 5);
  static const cv::Mat arm_texture = noise_texture({20, 70}, 7);
  static const cv::Mat walker_texture = noise_texture({60, 120}, 9);
  Scene s;
  s.image = background.clone();
  s.depth = cv::Mat(kHeight, kWidth, CV_32F, cv::Scalar(float(kFar)));
  if (walker) {
    const cv::Rect w(20 + (3 * t) % 220, 60, 60, 120);
    walker_texture.copyTo(s.image(w));
    s.depth(w).setTo(float(kWalker));
  }
  const double a = 0.15 * t;
  const cv::Point o(int(std::lround(140 + 40 * std::cos(a))),
                    int(std::lround(50 + 20 * std::sin(a))));
  const cv::Rect arm(o.x + 10, o.y + 40, 20, 70);
  arm_texture.copyTo(s.image(arm));
  for (int r = 0; r < arm.height; ++r)
    s.depth(arm).row(r).setTo(float(kObject + (kElbow - kObject) * (r + 1) / arm.height));
  const cv::Rect object(o.x, o.y, 40, 40);
  object_texture.copyTo(s.image(object));
  s.depth(object).setTo(float(kObject));
  s.object = {double(object.x), double(object.y), double(object.width), double(object.height)};
  return s;
}

MotionDetectorOptions human_mode_like(bool gate) {
  MotionDetectorOptions options;
  options.background_model = true;
  options.background_threshold = 12.0;
  options.difference_threshold = 8.0;
  options.min_blob_fraction = 0.005;
  options.smoothing = 1.0;
  if (gate) {
    options.depth_band_m = 0.08;
    options.max_target_depth_m = 1.2;
    options.track_depth_gate_m = 0.15;
  }
  return options;
}

// The share of frames (after the first 10) whose box has IoU ≥ 0.5 with the object's.
double share_on_object(bool gate, bool walker) {
  MotionDetector detector(human_mode_like(gate));
  const Eigen::Matrix3d K =
      (Eigen::Matrix3d() << 257.34, 0, 160, 0, 257.34, 120, 0, 0, 1).finished();
  int good = 0, counted = 0;
  for (int t = 0; t < 70; ++t) {
    const Scene s = scene(t, walker);
    const std::optional<MotionDetection> d =
        detector.update(s.image, K, Eigen::Matrix3d::Identity(), gate ? s.depth : cv::Mat());
    if (t < 10) continue;
    ++counted;
    if (d && iou(d->box, s.object) >= 0.5) ++good;
  }
  return double(good) / counted;
}

TEST(MotionDetectorDepthGate, TheBoxIsTheObjectNotTheArmReachingBackFromIt) {
  const double without = share_on_object(false, false), with = share_on_object(true, false);
  std::printf("[ depth gate ] object and arm: IoU >= 0.5 on %.2f without depth, %.2f with\n",
              without, with);
  EXPECT_LT(without, 0.2);  // the whole arm is in the box
  EXPECT_GE(with, 0.95);
}

TEST(MotionDetectorDepthGate, APersonWalkingFurtherAwayDoesNotTakeTheBox) {
  const double without = share_on_object(false, true), with = share_on_object(true, true);
  std::printf("[ depth gate ] with a walker: IoU >= 0.5 on %.2f without depth, %.2f with\n",
              without, with);
  EXPECT_LT(without, 0.2);
  EXPECT_GE(with, 0.95);
}

TEST(MotionDetectorDepthGate, ADepthMapOfAnotherSizeIsAnError) {
  MotionDetector detector(human_mode_like(true));
  const Scene s = scene(0, false);
  detector.update(s.image, Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), s.depth);
  try {
    detector.update(s.image, Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(),
                    cv::Mat(10, 10, CV_32F, cv::Scalar(1.0f)));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "MotionDetector.depth");
  }
}

}  // namespace
}  // namespace icub::perception
