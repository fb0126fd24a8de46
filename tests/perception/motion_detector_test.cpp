// MotionDetector on synthetic sequences: a textured panorama seen through a rotating pinhole
// camera (known K and R per frame) plus an independently moving textured patch.
#include "perception/motion_detector.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "common/error.hpp"
#include "perception/image_crop.hpp"

namespace icub::perception {
namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d intrinsics(double cx = 160.0, double cy = 120.0) {
  Eigen::Matrix3d K;
  K << 257.34, 0.0, cx, 0.0, 257.34, cy, 0.0, 0.0, 1.0;
  return K;
}

// Smooth random colour texture with a few sharp-edged shapes (like table edges and posters).
cv::Mat texture(cv::Size size, int cells, unsigned seed, int shapes) {
  cv::RNG rng(seed);
  cv::Mat coarse(cells * size.height / size.width + 1, cells, CV_8UC3);
  rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
  cv::Mat image;
  cv::resize(coarse, image, size, 0, 0, cv::INTER_CUBIC);
  {
    for (int i = 0; i < shapes; ++i) {
      const cv::Point p(rng.uniform(0, size.width), rng.uniform(0, size.height));
      const cv::Scalar colour(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256));
      if (i % 2 == 0)
        cv::rectangle(image, p, p + cv::Point(rng.uniform(20, 120), rng.uniform(20, 120)), colour,
                      cv::FILLED);
      else
        cv::circle(image, p, rng.uniform(10, 60), colour, cv::FILLED, cv::LINE_AA);
    }
  }
  return image;
}

struct Sequence {
  std::vector<cv::Mat> frames;
  std::vector<Eigen::Matrix3d> rotations;      // world from camera
  std::vector<std::optional<ImageBox>> truth;  // the object's box, if drawn
};

struct SequenceSpec {
  int frames = 90;
  double pan_amplitude_deg = 12.0;  // camera pan, sinusoid over `pan_period` frames
  double tilt_amplitude_deg = 4.0;
  double pan_period = 60.0;
  bool object = true;
  int object_first = 0, object_last = 1 << 30;  // frames in which the object is drawn
  double object_speed = 1.0;                    // scales the object's path speed
  bool plain_object = false;                    // one flat colour instead of a texture
  // Frames sampled from the panorama with the nearest pixel, as a renderer without
  // anti-aliasing does: sharp edges jump by whole pixels, which no warp of a past frame predicts.
  bool aliased = false;
  bool cluttered = false;  // a panorama of many small sharp-edged shapes
};

// The panorama is the image of the plane at infinity through a virtual camera K_p with identity
// rotation: a frame pixel x sees world direction R K⁻¹ x, i.e. panorama pixel K_p R K⁻¹ x.
Sequence make_sequence(const SequenceSpec& spec) {
  static const cv::Mat panorama = texture({1400, 1000}, 90, 7, 40);
  // A cluttered room: many small sharp-edged shapes.
  static const cv::Mat cluttered = texture({1400, 1000}, 90, 7, 1500);
  static const cv::Mat patch = texture({44, 40}, 6, 11, 0);
  const Eigen::Matrix3d K = intrinsics();
  const Eigen::Matrix3d Kp = intrinsics(700.0, 500.0);
  Sequence sequence;
  for (int i = 0; i < spec.frames; ++i) {
    const double phase = 2.0 * kPi * i / spec.pan_period;
    const double pan = spec.pan_amplitude_deg * kPi / 180.0 * std::sin(phase);
    const double tilt = spec.tilt_amplitude_deg * kPi / 180.0 * std::sin(0.7 * phase);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    cv::Mat M, frame;
    cv::eigen2cv(Eigen::Matrix3d(Kp * R * K.inverse()), M);
    cv::warpPerspective(
        spec.cluttered ? cluttered : panorama, frame, M, {kWidth, kHeight},
        (spec.aliased ? cv::INTER_NEAREST : cv::INTER_LINEAR) | cv::WARP_INVERSE_MAP);
    std::optional<ImageBox> truth;
    if (spec.object && i >= spec.object_first && i <= spec.object_last) {
      const double s = spec.object_speed * i;
      const int x = int(std::lround(140 + 90 * std::sin(0.045 * s)));
      const int y = int(std::lround(100 + 55 * std::sin(0.07 * s + 1.0)));
      if (spec.plain_object)
        frame(cv::Rect(x, y, patch.cols, patch.rows)).setTo(cv::Scalar(40, 60, 200));
      else
        patch.copyTo(frame(cv::Rect(x, y, patch.cols, patch.rows)));
      truth = ImageBox{double(x), double(y), double(patch.cols), double(patch.rows)};
    }
    sequence.frames.push_back(frame);
    sequence.rotations.push_back(R);
    sequence.truth.push_back(truth);
  }
  return sequence;
}

struct Outcome {
  double good_fraction = 0.0;  // frames (after warm-up, object visible) with IoU ≥ 0.5
  int boxes = 0;               // frames with a box
  int first_box = -1;
  double ms_per_frame = 0.0;
};

Outcome run(const Sequence& sequence, MotionDetectorOptions options, int warm_up = 5) {
  MotionDetector detector(options);
  const Eigen::Matrix3d K = intrinsics();
  Outcome outcome;
  int scored = 0, good = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < sequence.frames.size(); ++i) {
    const auto detection = detector.update(sequence.frames[i], K, sequence.rotations[i]);
    if (detection) {
      ++outcome.boxes;
      if (outcome.first_box < 0) outcome.first_box = int(i);
    }
    if (int(i) >= warm_up && sequence.truth[i]) {
      ++scored;
      if (detection && iou(detection->box, *sequence.truth[i]) >= 0.5) ++good;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.ms_per_frame = 1000.0 * seconds / sequence.frames.size();
  outcome.good_fraction = scored > 0 ? double(good) / scored : 0.0;
  return outcome;
}

TEST(EgoMotionHomography, MapsAWorldDirectionBetweenTheTwoCameras) {
  const Eigen::Matrix3d K = intrinsics();
  const Eigen::Matrix3d R_prev =
      Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  const Eigen::Matrix3d R_cur =
      Eigen::AngleAxisd(-0.05, Eigen::Vector3d(1, 0.3, 0).normalized()).toRotationMatrix();
  const Eigen::Vector3d direction = Eigen::Vector3d(0.1, -0.05, 1.0).normalized();  // world
  const Eigen::Vector3d x_prev = K * (R_prev.transpose() * direction);
  const Eigen::Vector3d x_cur = K * (R_cur.transpose() * direction);
  const Eigen::Vector3d mapped = ego_motion_homography(K, R_prev, R_cur) * x_prev;
  EXPECT_NEAR(mapped.x() / mapped.z(), x_cur.x() / x_cur.z(), 1e-9);
  EXPECT_NEAR(mapped.y() / mapped.z(), x_cur.y() / x_cur.z(), 1e-9);
}

TEST(MotionDetector, TracksAnIndependentlyMovingObjectWhileTheCameraPans) {
  const Sequence sequence = make_sequence({});
  const Outcome outcome = run(sequence, {});
  std::printf("difference residual: IoU>=0.5 on %.3f of frames, %.2f ms/frame\n",
              outcome.good_fraction, outcome.ms_per_frame);
  EXPECT_GE(outcome.good_fraction, 0.8);
}

TEST(MotionDetector, WithoutEgoMotionCompensationTheQualityDrops) {
  const Sequence sequence = make_sequence({});
  MotionDetectorOptions options;
  const double with = run(sequence, options).good_fraction;
  options.compensate_ego_motion = false;
  const double without = run(sequence, options).good_fraction;
  std::printf("IoU>=0.5 fraction: %.3f compensated, %.3f uncompensated\n", with, without);
  EXPECT_LT(without, 0.4);
  EXPECT_LT(without, with - 0.4);
}

TEST(MotionDetector, TheBackgroundModelSeesTheWholeOfAPlainSlowObject) {
  // A flat-coloured patch moving ~2 px per frame: frame differencing sees two thin edge strips
  // (the opening removes them), the rotation-compensated background the whole patch.
  SequenceSpec spec;
  spec.plain_object = true;
  spec.object_speed = 0.5;
  const Sequence sequence = make_sequence(spec);
  MotionDetectorOptions options;
  const Outcome differencing = run(sequence, options);
  options.background_model = true;
  const Outcome background = run(sequence, options);
  std::printf(
      "plain slow patch, IoU>=0.5 on %.3f (differencing) / %.3f (background), "
      "%.2f / %.2f ms/frame\n",
      differencing.good_fraction, background.good_fraction, differencing.ms_per_frame,
      background.ms_per_frame);
  EXPECT_GE(background.good_fraction, 0.8);
  EXPECT_GT(background.good_fraction, differencing.good_fraction + 0.2);
  // Textured objects and a static scene stay as they were.
  EXPECT_GE(run(make_sequence({}), options).good_fraction, 0.8);
  SequenceSpec empty;
  empty.object = false;
  EXPECT_EQ(run(make_sequence(empty), options).boxes, 0);
}

// Human mode's thresholds (a change of 8 grey levels, 12 from the background) on aliased frames
// of a cluttered room:
// the sharp edges' whole-pixel jumps depart from the warped background and join the object's blob;
// the registration tolerance takes them out.
TEST(MotionDetector, RegistrationToleranceIgnoresAliasedEdgesAndKeepsTheObject) {
  MotionDetectorOptions options;
  options.difference_threshold = 8.0;
  options.background_model = true;
  options.background_threshold = 12.0;
  options.background.absorb_after_frames = 4;
  options.min_blob_fraction = 0.005;
  SequenceSpec still;
  still.object = false;
  still.aliased = still.cluttered = true;
  SequenceSpec moving;
  moving.aliased = moving.cluttered = true;
  const Outcome plain_empty = run(make_sequence(still), options);
  const Outcome plain_object = run(make_sequence(moving), options);
  options.registration_error_px = 1.0;
  const Outcome tolerant_empty = run(make_sequence(still), options);
  const Outcome tolerant_object = run(make_sequence(moving), options);
  std::printf(
      "aliased edges: boxes without an object %d (plain) / %d (tolerant); IoU>=0.5 on %.3f / "
      "%.3f\n",
      plain_empty.boxes, tolerant_empty.boxes, plain_object.good_fraction,
      tolerant_object.good_fraction);
  EXPECT_EQ(tolerant_empty.boxes, 0);
  EXPECT_GE(tolerant_object.good_fraction, 0.95);
  EXPECT_GT(tolerant_object.good_fraction, plain_object.good_fraction + 0.05);
}

TEST(MotionDetector, StaticSceneWithAMovingCameraGivesNoBox) {
  SequenceSpec spec;
  spec.object = false;
  EXPECT_EQ(run(make_sequence(spec), {}).boxes, 0);
}

TEST(MotionDetector, OneFrameFlashGivesNoBox) {
  SequenceSpec spec;
  spec.object_first = spec.object_last = 30;
  EXPECT_EQ(run(make_sequence(spec), {}).boxes, 0);
}

TEST(MotionDetector, ABoxAppearsOnTheThirdFrameOfMotion) {
  SequenceSpec spec;
  spec.object_first = 20;  // drawn (and moving) from frame 20 on
  const Outcome outcome = run(make_sequence(spec), {});
  EXPECT_EQ(outcome.first_box, 22);  // motion frames 20, 21, 22 → persistence 3
  MotionDetectorOptions five;
  five.min_persistence_frames = 5;
  EXPECT_EQ(run(make_sequence(spec), five).first_box, 24);
}

TEST(MotionDetector, ResetForgetsThePreviousFrame) {
  const Sequence sequence = make_sequence({});
  MotionDetector detector;
  for (int i = 0; i < 10; ++i)
    detector.update(sequence.frames[i], intrinsics(), sequence.rotations[i]);
  detector.reset();
  EXPECT_FALSE(detector.update(sequence.frames[10], intrinsics(), sequence.rotations[10]));
  EXPECT_FALSE(detector.update(sequence.frames[11], intrinsics(), sequence.rotations[11]));
}

TEST(MotionDetector, BadOptionsAndImagesAreErrorsNamingTheField) {
  MotionDetectorOptions options;
  options.min_persistence_frames = 0;
  try {
    MotionDetector detector(options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "MotionDetectorOptions.min_persistence_frames");
  }
  options = {};
  options.smoothing = 0.0;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.hold_lookback_frames = -1;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.downsample = 3;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.depth_band_m = -0.1;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.max_target_depth_m = 0.0;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.track_depth_gate_m = -1.0;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.takeover_frames = -1;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.registration_error_px = -0.5;
  try {
    options.check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "MotionDetectorOptions.registration_error_px");
  }
  options = {};
  options.background.learning_rate = 0.0;
  try {
    options.check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "BackgroundModelOptions.learning_rate");
  }
  MotionDetector detector;
  EXPECT_THROW(detector.update(cv::Mat(), intrinsics(), Eigen::Matrix3d::Identity()), Error);
  EXPECT_THROW(
      detector.update(cv::Mat(10, 10, CV_32FC1), intrinsics(), Eigen::Matrix3d::Identity()), Error);
}

TEST(CropSquare, ShiftKeepsTheWindowInsideTheImage) {
  cv::Mat image(240, 320, CV_8UC1);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.at<unsigned char>(y, x) = (unsigned char)((x + 3 * y) % 251);
  const ImageCrop centred = crop_square(image, {100, 100, 20, 20}, 80);
  EXPECT_EQ(centred.window, cv::Rect(70, 70, 80, 80));
  EXPECT_EQ(cv::norm(centred.image, image(cv::Rect(70, 70, 80, 80)), cv::NORM_INF), 0.0);
  const ImageCrop corner = crop_square(image, {300, 0, 20, 10}, 80);
  EXPECT_EQ(corner.window, cv::Rect(240, 0, 80, 80));
  EXPECT_EQ(corner.image.size(), cv::Size(80, 80));
  EXPECT_THROW(crop_square(image, {0, 0, 1, 1}, 241), Error);
  EXPECT_THROW(crop_square(image, {0, 0, 1, 1}, 0), Error);
}

TEST(CropSquare, PadFillsOutsidePixels) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(10, 20, 30));
  const ImageCrop crop =
      crop_square(image, {0, 0, 0, 0}, 160, CropBorder::pad, cv::Scalar(0, 0, 0));
  EXPECT_EQ(crop.window, cv::Rect(-80, -80, 160, 160));
  EXPECT_EQ(crop.image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(crop.image.at<cv::Vec3b>(100, 100), cv::Vec3b(10, 20, 30));
  EXPECT_EQ(cv::countNonZero(crop.image.reshape(1)), 80 * 80 * 3);
}

TEST(CropSquare, DefaultSidesFollowTheRealApp) {
  EXPECT_EQ(default_crop_side(CropMode::human, {320, 240}), 80);
  EXPECT_EQ(default_crop_side(CropMode::robot, {320, 240}), 160);
  EXPECT_EQ(default_crop_side(CropMode::robot, {640, 480}), 320);
}

}  // namespace
}  // namespace icub::perception
