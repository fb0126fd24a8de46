// RotationCompensatedBackground: a static scene seen through a rotating pinhole camera is
// predicted from the learnt panorama (also after the view leaves it and it is re-anchored), a
// foreground object is not learnt until it has stood still for absorb_after_frames, and bad
// options name the field.
#include "perception/rotation_compensated_background.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"

namespace icub::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d intrinsics(double cx, double cy) {
  Eigen::Matrix3d K;
  K << 257.34, 0.0, cx, 0.0, 257.34, cy, 0.0, 0.0, 1.0;
  return K;
}

// A smooth grey texture: the image of the plane at infinity through K_p (identity rotation).
const cv::Mat& panorama() {
  static const cv::Mat image = [] {
    cv::RNG rng(5);
    cv::Mat coarse(40, 56, CV_8U);
    rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
    cv::Mat out;
    cv::resize(coarse, out, {1400, 1000}, 0, 0, cv::INTER_CUBIC);
    return out;
  }();
  return image;
}

Eigen::Matrix3d rotation(double pan_deg, double tilt_deg) {
  return (Eigen::AngleAxisd(pan_deg * kPi / 180.0, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(tilt_deg * kPi / 180.0, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

cv::Mat view(const Eigen::Matrix3d& R) {
  const Eigen::Matrix3d K = intrinsics(160.0, 120.0), Kp = intrinsics(700.0, 500.0);
  cv::Mat M, frame;
  cv::eigen2cv(Eigen::Matrix3d(Kp * R * K.inverse()), M);
  cv::warpPerspective(panorama(), frame, M, {320, 240}, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
  return frame;
}

// Mean |frame − prediction| over the known pixels, and the known fraction of the view.
std::pair<double, double> prediction_error(RotationCompensatedBackground& background,
                                           const Eigen::Matrix3d& R) {
  cv::Mat known;
  const cv::Mat expected = background.predict({320, 240}, intrinsics(160, 120), R, known);
  cv::Mat difference;
  cv::absdiff(view(R), expected, difference);
  const double fraction = cv::countNonZero(known) / double(known.total());
  return {cv::mean(difference, known)[0], fraction};
}

TEST(RotationCompensatedBackground, PredictsAStaticSceneFromAnyRotation) {
  RotationCompensatedBackground background;
  cv::Mat known;
  EXPECT_EQ(cv::countNonZero(background.predict({320, 240}, intrinsics(160, 120),
                                                Eigen::Matrix3d::Identity(), known)),
            0);
  EXPECT_EQ(cv::countNonZero(known), 0);  // nothing learnt yet
  // Learn while panning ±10°, then predict views it has not seen from exactly there.
  for (int i = 0; i < 40; ++i) {
    const Eigen::Matrix3d R = rotation(10.0 * std::sin(0.3 * i), 3.0 * std::cos(0.2 * i));
    background.learn(view(R), cv::Mat(), cv::Mat(), intrinsics(160, 120), R);
  }
  const auto [error, known_fraction] = prediction_error(background, rotation(4.3, -1.7));
  EXPECT_LT(error, 2.0);
  // Not all: a ±10° pan reaches the 80 px margin, re-anchoring drops what falls outside.
  EXPECT_GT(known_fraction, 0.9);
  // A view far outside the panorama re-anchors it; the overlap is still predicted.
  const Eigen::Matrix3d far = rotation(30.0, 0.0);
  background.learn(view(far), cv::Mat(), cv::Mat(), intrinsics(160, 120), far);
  const auto [error_far, known_far] = prediction_error(background, rotation(25.0, 0.0));
  EXPECT_LT(error_far, 2.0);
  EXPECT_GT(known_far, 0.99);
  const auto [error_back, known_back] = prediction_error(background, rotation(8.0, 0.0));
  EXPECT_LT(error_back, 2.0);
  EXPECT_GT(known_back, 0.5);  // what the re-anchored panorama kept of the old one
}

TEST(RotationCompensatedBackground, ForegroundIsLearntOnlyAfterStandingStill) {
  BackgroundModelOptions options;
  options.absorb_after_frames = 5;
  options.learning_rate = 0.5;
  RotationCompensatedBackground background(options);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity(), K = intrinsics(160, 120);
  const cv::Mat scene = view(R);
  background.learn(scene, cv::Mat(), cv::Mat(), K, R);
  // An object appears (changed this frame) and then stands still, marked foreground.
  cv::Mat with_object = scene.clone();
  const cv::Rect object(100, 80, 60, 50);
  with_object(object).setTo(255);
  cv::Mat mask = cv::Mat::zeros(scene.size(), CV_8U);
  mask(object).setTo(255);
  auto object_in_background = [&] {
    cv::Mat known;
    return cv::mean(background.predict(scene.size(), K, R, known)(object))[0];
  };
  const double before = object_in_background();
  background.learn(with_object, mask, mask, K, R);  // the frame it arrived: changed
  for (int i = 0; i < 5; ++i) background.learn(with_object, cv::Mat(), mask, K, R);
  EXPECT_NEAR(object_in_background(), before, 0.5);  // not learnt while it is fresh
  for (int i = 0; i < 6; ++i) background.learn(with_object, cv::Mat(), mask, K, R);
  EXPECT_GT(object_in_background(), 250.0);  // stood still too long: absorbed
}

TEST(RotationCompensatedBackground, BadOptionsNameTheField) {
  auto field = [](BackgroundModelOptions o) -> std::string {
    try {
      o.check();
    } catch (const Error& e) {
      return e.field().value_or("");
    }
    return "(no error)";
  };
  BackgroundModelOptions o;
  EXPECT_EQ(field(o), "(no error)");
  o.margin = -1;
  EXPECT_EQ(field(o), "BackgroundModelOptions.margin");
  o = {};
  o.learning_rate = 1.5;
  EXPECT_EQ(field(o), "BackgroundModelOptions.learning_rate");
  o = {};
  o.absorb_after_frames = -2;
  EXPECT_EQ(field(o), "BackgroundModelOptions.absorb_after_frames");
  RotationCompensatedBackground background;
  EXPECT_THROW(background.learn(cv::Mat(10, 10, CV_8UC3), cv::Mat(), cv::Mat(), intrinsics(5, 5),
                                Eigen::Matrix3d::Identity()),
               Error);
}

}  // namespace
}  // namespace icub::perception
