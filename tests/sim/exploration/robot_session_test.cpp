// Robot-mode sessions (sim/exploration/robot_session.hpp): the crop box around the hand contains
// the object's projected centre on ≥ 95% of the frames, a physically grasped object stays in
// the hand through the exploration, the weld fallback catches an object the fingers cannot hold,
// the visible fraction is a fraction and drops below 1 when the hand hides part of the object,
// the same options give the same pixels, the calibration error is one fixed offset per session,
// each hand-over holds the object differently (by the seed), the day's clutter is moved from
// under the hand, and bad options name their field. Also the hand crop box on its own.
#include "sim/exploration/robot_session.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "common/error.hpp"
#include "sim/exploration/hand_crop_box.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {
namespace {

RobotSessionOptions short_session(const std::string& object, double seconds) {
  RobotSessionOptions options;
  options.common.object = object;
  options.common.seed = 5;
  options.common.duration_s = seconds;
  options.common.outputs.frame_rate = 10.0;  // fewer renders; the physics runs the same 2 ms steps
  return options;
}

struct SessionRun {
  std::vector<Frame> frames;
  RobotGraspReport report;
  std::vector<double> centre_to_palm;  // m, per frame: held object centre to the palm centre
  double frames_per_s = 0.0;           // captured frames per wall-clock second (no set-up)
};

SessionRun run(const RobotSessionOptions& options) {
  RobotSession session(options);
  const ObjectSpec& spec = ObjectCatalogue::builtin().get(options.common.object);
  SessionRun result;
  const auto start = std::chrono::steady_clock::now();
  while (!session.done()) {
    result.frames.push_back(session.next_frame());
    const World& world = session.world();
    const Pose object = world.object_pose(RobotSession::held_object_name);
    const Eigen::Vector3d centre =
        object.position + object.rotation * Eigen::Vector3d(0, 0, spec.size.z() / 2);
    const Eigen::Vector3d palm = world.robot()->palm_pose(world.data(), Side::right).position;
    result.centre_to_palm.push_back((centre - palm).norm());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.frames_per_s = result.frames.size() / seconds;
  result.report = session.grasp_report();
  return result;
}

double contains_centre_fraction(const std::vector<Frame>& frames) {
  int hits = 0;
  for (const Frame& f : frames)
    hits += f.box_detected && f.object_centre_px && f.box_detected->contains(*f.object_centre_px);
  return static_cast<double>(hits) / frames.size();
}

TEST(RobotSession, PhysicalGraspKeepsTheBottleInTheHandAndTheBoxOnIt) {
  RobotSessionOptions options = short_session("bottle_1", 4.0);
  options.hold = RobotHold::physical;
  const SessionRun r = run(options);
  ASSERT_EQ(r.frames.size(), 40u);
  EXPECT_TRUE(r.report.fingers_held_at_handover);
  EXPECT_FALSE(r.report.weld_engaged);
  // The hand-over puts the centre 3-4 cm from the palm centre; falling would take it away.
  const double initial = r.centre_to_palm.front();
  double worst = 0.0;
  for (double d : r.centre_to_palm) worst = std::max(worst, std::abs(d - initial));
  std::cout << "bottle_1: centre to palm " << initial * 1000 << " mm, varies by " << worst * 1000
            << " mm; max slip " << r.report.max_slip_m * 1000 << " mm; " << r.frames_per_s
            << " frames/s (320x240, 10 frames per simulated s)\n";
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(r.report.max_slip_m, 0.02);

  const double contains = contains_centre_fraction(r.frames);
  std::cout << "box contains the centre on " << contains * 100 << "% of frames\n";
  EXPECT_GE(contains, 0.95);

  int occluded = 0, seen = 0;
  ASSERT_TRUE(r.frames.front().object_centre_px);
  Eigen::Vector2d first_centre(r.frames.front().object_centre_px->x,
                               r.frames.front().object_centre_px->y);
  double moved_px = 0.0;
  for (const Frame& f : r.frames) {
    EXPECT_EQ(f.mode, ExplorationMode::robot);
    EXPECT_EQ(f.object, "bottle_1");
    EXPECT_EQ(f.category, "bottle");
    EXPECT_NEAR(f.t, 0.1 * f.index, 1e-9);
    EXPECT_GE(f.visible_fraction, 0.0);
    EXPECT_LE(f.visible_fraction, 1.0);
    occluded += f.visible_fraction < 0.99 ? 1 : 0;
    seen += f.box_true ? 1 : 0;
    ASSERT_EQ(f.crop.rows, 160);
    ASSERT_EQ(f.crop.cols, 160);
    EXPECT_EQ(f.rgb.size(), cv::Size(320, 240));
    EXPECT_TRUE(f.joints.count("r_elbow"));
    if (f.box_true) {
      EXPECT_GT(f.iou, 0.3) << "frame " << f.index;
    }
    moved_px = std::max(
        moved_px,
        (Eigen::Vector2d(f.object_centre_px->x, f.object_centre_px->y) - first_centre).norm());
  }
  EXPECT_EQ(seen, 40);
  EXPECT_GT(occluded, 0) << "the fingers never hid any of the bottle";
  // The gaze keeps the moving hand near the image centre: the object stays in view (seen on
  // every frame) although the arm moves it around; its image does move a little.
  EXPECT_GT(moved_px, 1.0);
  // The joints moved: the arm explores.
  EXPECT_GT(std::abs(r.frames.back().joints.at("r_elbow") - r.frames.front().joints.at("r_elbow")) +
                std::abs(r.frames.back().joints.at("r_shoulder_pitch") -
                         r.frames.front().joints.at("r_shoulder_pitch")),
            0.05);
}

TEST(RobotSession, WeldCatchesAnObjectTheFingersCannotHold) {
  // The mug's 8 cm body is too wide for the iCub's fingers to wrap (measured: no finger holds).
  const SessionRun r = run(short_session("mug_1", 2.0));
  EXPECT_FALSE(r.report.fingers_held_at_handover);
  EXPECT_TRUE(r.report.weld_engaged);
  EXPECT_EQ(r.report.weld_engaged_t, std::optional(0.0));
  EXPECT_LT(r.report.max_slip_m, 0.02);
  for (double d : r.centre_to_palm) EXPECT_LT(d, 0.1);
  EXPECT_GE(contains_centre_fraction(r.frames), 0.95);
}

TEST(RobotSession, SameOptionsSamePixelsAndTheCalibrationErrorIsOneOffset) {
  RobotSessionOptions options = short_session("car_1", 0.4);
  const SessionRun a = run(options), b = run(options);
  options.calibration_error_px = 8.0;
  const SessionRun c = run(options);
  ASSERT_EQ(a.frames.size(), 4u);
  ASSERT_EQ(b.frames.size(), 4u);
  ASSERT_EQ(c.frames.size(), 4u);
  std::optional<cv::Point2d> offset;
  for (size_t k = 0; k < a.frames.size(); ++k) {
    const Frame &fa = a.frames[k], &fb = b.frames[k], &fc = c.frames[k];
    EXPECT_EQ(cv::norm(fa.rgb, fb.rgb, cv::NORM_INF), 0.0) << "frame " << k;
    EXPECT_EQ(cv::norm(fa.crop, fb.crop, cv::NORM_INF), 0.0) << "frame " << k;
    ASSERT_TRUE(fa.box_detected && fb.box_detected && fc.box_detected);
    EXPECT_EQ(*fa.box_detected, *fb.box_detected);
    EXPECT_EQ(fa.visible_fraction, fb.visible_fraction);
    // The calibration error moves the box only (the same motion, the same images).
    EXPECT_EQ(cv::norm(fa.rgb, fc.rgb, cv::NORM_INF), 0.0);
    const cv::Point2d shift = fc.box_detected->centre() - fa.box_detected->centre();
    if (!offset) offset = shift;
    EXPECT_NEAR(shift.x, offset->x, 1e-6);
    EXPECT_NEAR(shift.y, offset->y, 1e-6);
  }
  const double length = std::hypot(offset->x, offset->y);
  std::cout << "calibration offset " << *offset << " px (sigma 8)\n";
  EXPECT_GT(length, 0.1);
  EXPECT_LT(length, 8.0 * 5.0);
}

TEST(RobotSession, EachHandOverHoldsTheObjectDifferently) {
  // A person hands the object over differently each time: the seed picks the face against the
  // palm, the slant and where along it the fingers close; the same seed, the same hand-over.
  auto object_in_hand = [](std::uint64_t seed) {
    RobotSessionOptions options = short_session("bottle_1", 0.1);
    options.common.seed = seed;
    options.hold = RobotHold::weld;  // the hand-over's pose, not where friction lets it settle
    RobotSession session(options);
    const World& world = session.world();
    const FramePose palm = world.robot()->palm_pose(world.data(), Side::right);
    const Pose object = world.object_pose(RobotSession::held_object_name);
    Eigen::Isometry3d hand = Eigen::Isometry3d::Identity(), held = hand;
    hand.linear() = palm.rotation;
    hand.translation() = palm.position;
    held.linear() = object.rotation.toRotationMatrix();
    held.translation() = object.position;
    return Eigen::Isometry3d(hand.inverse() * held);
  };
  const Eigen::Vector3d size = ObjectCatalogue::builtin().get("bottle_1").size;
  std::vector<Eigen::Isometry3d> grasps;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) grasps.push_back(object_in_hand(seed));
  EXPECT_TRUE(object_in_hand(3).isApprox(grasps[2], 1e-9));
  int different = 0;
  for (size_t k = 1; k < grasps.size(); ++k) {
    const double angle =
        Eigen::AngleAxisd(grasps[0].linear().transpose() * grasps[k].linear()).angle();
    different += angle > 0.2 ? 1 : 0;
    // Wherever it is held, the object's centre stays in the palm: 3-4 cm towards the wrist and
    // off the palm, and along the wrapping axis at most a quarter of (length - finger span).
    const Eigen::Vector3d centre = grasps[k] * Eigen::Vector3d(0, 0, 0.5 * size.z());
    EXPECT_LT(std::abs(centre.y()), 0.25 * (size.maxCoeff() - 0.06) + 0.01) << "seed " << k + 1;
    EXPECT_LT(centre.norm(), 0.03 + 0.5 * size.minCoeff() + 0.01 + std::abs(centre.y()))
        << "seed " << k + 1;
  }
  EXPECT_GE(different, 3) << "the hand-overs all look alike";
}

TEST(RobotSession, ClutterUnderTheHandIsMovedAway) {
  RobotSessionOptions options = short_session("can_1", 0.1);
  options.common.day.clutter_objects = 8;  // some land under the hand's exploration box
  options.common.day.seed = 11;
  RobotSession session(options);
  const World& world = session.world();
  const Eigen::Vector2d palm =
      world.robot()->palm_pose(world.data(), Side::right).position.head<2>();
  int clutter = 0;
  for (const std::string& name : world.object_names()) {
    if (name == RobotSession::held_object_name) continue;
    ++clutter;
    const Pose pose = world.object_pose(name);
    EXPECT_GE((pose.position.head<2>() - palm).norm(), 0.15) << name;
    // Still standing on the table top.
    EXPECT_NEAR(pose.position.z(), world.spec().table.height, 0.01) << name;
  }
  EXPECT_EQ(clutter, 8);
}

std::string field_of(const RobotSessionOptions& options) {
  try {
    options.check();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
    return e.field().value_or("");
  }
  return "(accepted)";
}

TEST(RobotSessionOptions, BadOptionsNameTheirField) {
  RobotSessionOptions good;
  good.common.object = "mug_1";
  EXPECT_EQ(field_of(good), "(accepted)");
  auto with = [&](auto change) {
    RobotSessionOptions o = good;
    change(o);
    return field_of(o);
  };
  EXPECT_EQ(with([](auto& o) { o.common.object = ""; }), "RobotSessionOptions.object");
  EXPECT_EQ(with([](auto& o) { o.common.object = "mug_9"; }), "RobotSessionOptions.object");
  EXPECT_EQ(with([](auto& o) { o.common.duration_s = 0.0; }), "RobotSessionOptions.duration_s");
  EXPECT_EQ(with([](auto& o) { o.calibration_error_px = -1.0; }),
            "RobotSessionOptions.calibration_error_px");
  EXPECT_EQ(with([](auto& o) { o.slip_tolerance_m = 0.0; }),
            "RobotSessionOptions.slip_tolerance_m");
  EXPECT_EQ(with([](auto& o) { o.hold = static_cast<RobotHold>(7); }), "RobotSessionOptions.hold");
  EXPECT_EQ(with([](auto& o) { o.common.outputs.width = 8; }), "RobotSessionOptions.outputs.width");
  EXPECT_EQ(with([](auto& o) { o.common.outputs.frame_rate = 0.0; }),
            "RobotSessionOptions.outputs.frame_rate");
  EXPECT_EQ(with([](auto& o) { o.common.outputs.crop_side = 500; }),
            "RobotSessionOptions.outputs.crop_side");
  EXPECT_EQ(with([](auto& o) { o.common.day.camera_noise_sigma = -1.0; }),
            "RobotSessionOptions.day.camera_noise_sigma");
  // The factory checks too.
  RobotSessionOptions bad = good;
  bad.common.object = "mug_9";
  EXPECT_THROW(make_robot_session(bad), Error);
}

TEST(HandCropBox, IsTheCropSquareAroundTheProjectedHand) {
  Eigen::Matrix3d K;
  K << 200, 0, 160, 0, 200, 120, 0, 0, 1;
  const Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();  // looks along world +z
  // u = 160 + 200·0.05/0.5 = 180, v = 120 − 200·0.1/0.5 = 80: the square's corner 80 px up-left.
  const Eigen::Vector3d hand(0.05, -0.1, 0.5);
  const auto box = hand_crop_box(hand, K, camera, {320, 240}, 160);
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->x, 100.0, 1e-9);
  EXPECT_NEAR(box->y, 0.0, 1e-9);
  EXPECT_EQ(box->width, 160.0);
  EXPECT_EQ(box->height, 160.0);
  const auto shifted = hand_crop_box(hand, K, camera, {320, 240}, 160, {5.0, -3.0});
  ASSERT_TRUE(shifted);
  EXPECT_NEAR(shifted->x, 105.0, 1e-9);
  EXPECT_NEAR(shifted->y, -3.0, 1e-9);  // not clipped: the crop shifts it into the image
  // Nothing when the hand projects outside the image or lies behind the camera.
  EXPECT_FALSE(hand_crop_box({0.5, 0.0, 0.5}, K, camera, {320, 240}, 160));  // u = 360
  EXPECT_FALSE(hand_crop_box({0.0, 0.0, -0.2}, K, camera, {320, 240}, 160));
}

TEST(HandCropBox, CalibrationOffsetIsSeededGaussian) {
  EXPECT_EQ(calibration_offset(0.0, 3), cv::Point2d(0.0, 0.0));
  EXPECT_EQ(calibration_offset(4.0, 3), calibration_offset(4.0, 3));
  double sum_sq = 0.0;
  const int n = 4000;
  for (int s = 0; s < n; ++s) {
    const cv::Point2d p = calibration_offset(4.0, s);
    sum_sq += p.x * p.x + p.y * p.y;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / (2 * n)), 4.0, 0.2);  // per-component std-dev
}

}  // namespace
}  // namespace icub::sim
