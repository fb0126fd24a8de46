// Smooth random trajectories: determinism, bounds, continuity, pauses and the Transformations
// presets moving along the right axes only.
#include "sim/control/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace icub::sim {
namespace {

constexpr double kStep = 1e-3;  // finite-difference step (s)

Eigen::Vector3d finite_angular_velocity(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1,
                                        double h) {
  const Eigen::AngleAxisd delta(q1 * q0.conjugate());  // world-frame increment
  return delta.axis() * delta.angle() / h;
}

CameraFrame tilted_camera() {
  CameraFrame camera;
  camera.position = Eigen::Vector3d(0.1, -0.2, 0.4);
  camera.world_from_camera =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, 1.0, -0.2).normalized()).toRotationMatrix();
  return camera;
}

TEST(HumanTrajectory, SameSeedSameCurveOtherSeedOtherCurve) {
  const HumanTrajectoryOptions options;
  const SmoothTrajectory a = make_human_trajectory(options, 7),
                         b = make_human_trajectory(options, 7);
  const SmoothTrajectory c = make_human_trajectory(options, 8);
  double difference = 0.0;
  for (double t = 0.0; t <= options.duration_s; t += 0.37) {
    EXPECT_EQ(a.sample(t).position, b.sample(t).position);
    EXPECT_EQ(a.sample(t).orientation.coeffs(), b.sample(t).orientation.coeffs());
    difference = std::max(difference, (a.sample(t).position - c.sample(t).position).norm());
  }
  EXPECT_GT(difference, 0.02);
}

TEST(HumanTrajectory, StaysInTheVolumeWithinTheSpeedAndAccelerationBounds) {
  HumanTrajectoryOptions options;
  options.duration_s = 30.0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const SmoothTrajectory trajectory = make_human_trajectory(options, seed);
    double travelled = 0.0, max_speed = 0.0, max_acceleration = 0.0, max_angular = 0.0;
    double turned = 0.0;
    TrajectorySample previous = trajectory.sample(0.0);
    for (double t = kStep; t <= options.duration_s; t += kStep) {
      const TrajectorySample s = trajectory.sample(t);
      ASSERT_TRUE(options.volume.exteriorDistance(s.position) < 1e-12) << "t " << t;
      // Analytic velocities agree with finite differences (continuity of p and R).
      const Eigen::Vector3d v_fd = (s.position - previous.position) / kStep;
      const Eigen::Vector3d v_mid = 0.5 * (s.linear_velocity + previous.linear_velocity);
      ASSERT_LT((v_fd - v_mid).norm(), 1e-3) << "t " << t;
      const Eigen::Vector3d w_fd =
          finite_angular_velocity(previous.orientation, s.orientation, kStep);
      const Eigen::Vector3d w_mid = 0.5 * (s.angular_velocity + previous.angular_velocity);
      ASSERT_LT((w_fd - w_mid).norm(), 1e-2) << "t " << t;
      max_speed = std::max(max_speed, s.linear_velocity.norm());
      max_angular = std::max(max_angular, s.angular_velocity.norm());
      max_acceleration =
          std::max(max_acceleration, (s.linear_velocity - previous.linear_velocity).norm() / kStep);
      travelled += (s.position - previous.position).norm();
      turned += w_fd.norm() * kStep;
      previous = s;
    }
    EXPECT_LE(max_speed, options.limits.max_speed * (1 + 1e-9));
    EXPECT_LE(max_angular, options.limits.max_angular_speed * (1 + 1e-9));
    EXPECT_LE(max_acceleration, options.limits.max_acceleration * 1.01);
    EXPECT_GT(max_speed, 0.3 * options.limits.max_speed);  // it does move...
    EXPECT_GT(travelled, 0.5);                             // ...several volume widths
    EXPECT_GT(turned, 3.0);                                // and turns about
  }
}

TEST(HumanTrajectory, PausesWhenAskedAndOnlyThen) {
  HumanTrajectoryOptions options;
  options.duration_s = 30.0;
  options.speed.pause_probability = 1.0;
  const SmoothTrajectory pausing = make_human_trajectory(options, 5);
  double paused = 0.0;
  for (double t = 0.0; t <= options.duration_s; t += 0.01) {
    const TrajectorySample s = pausing.sample(t);
    if (s.speed_factor == 0.0) {
      paused += 0.01;
      EXPECT_EQ(s.linear_velocity.norm(), 0.0);
      EXPECT_EQ(s.angular_velocity.norm(), 0.0);
    }
  }
  EXPECT_GT(paused, 3.0);
  options.speed.pause_probability = 0.0;
  const SmoothTrajectory moving = make_human_trajectory(options, 5);
  for (double t = 0.0; t <= options.duration_s; t += 0.01)
    ASSERT_GE(moving.sample(t).speed_factor, options.speed.min_speed_factor - 1e-12);
}

TEST(HumanTrajectory, BadOptionsNameTheField) {
  HumanTrajectoryOptions options;
  options.limits.max_speed = 0.0;
  try {
    make_human_trajectory(options, 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "MotionLimits.max_speed");
  }
  options = {};
  options.volume = Eigen::AlignedBox3d(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1));
  EXPECT_THROW(make_human_trajectory(options, 1), Error);
  options = {};
  options.speed.pause_probability = 1.5;
  EXPECT_THROW(make_human_trajectory(options, 1), Error);
}

struct Motion {
  double position_range_x = 0, position_range_y = 0, position_range_z = 0;  // camera axes (m)
  double spin_about_z = 0, spin_in_plane = 0;  // ∫|ω·axis| dt (rad)
  double max_off_axis = 0;                     // largest velocity component that must be zero
};

Motion measure(Transformation transformation, const CameraFrame& camera) {
  TransformationOptions options;
  const SmoothTrajectory trajectory =
      make_transformation_trajectory(transformation, camera, options, 3);
  const Eigen::Matrix3d R = camera.world_from_camera;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  Motion m;
  for (double t = 0.0; t <= options.duration_s; t += 0.01) {
    const TrajectorySample s = trajectory.sample(t);
    const Eigen::Vector3d p = R.transpose() * (s.position - camera.position);  // camera frame
    const Eigen::Vector3d v = R.transpose() * s.linear_velocity;
    const Eigen::Vector3d w = R.transpose() * s.angular_velocity;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    m.spin_about_z += std::abs(w.z()) * 0.01;
    m.spin_in_plane += w.head<2>().norm() * 0.01;
    switch (transformation) {
      case Transformation::rot2d:
        m.max_off_axis = std::max({m.max_off_axis, v.norm(), w.head<2>().norm()});
        break;
      case Transformation::rot3d:
        m.max_off_axis = std::max({m.max_off_axis, v.norm(), std::abs(w.z())});
        break;
      case Transformation::scale:
        m.max_off_axis = std::max({m.max_off_axis, w.norm(), v.head<2>().norm()});
        break;
      case Transformation::transl:
        m.max_off_axis = std::max({m.max_off_axis, w.norm(), std::abs(v.z())});
        break;
      case Transformation::mix:
        break;
    }
  }
  m.position_range_x = hi.x() - lo.x();
  m.position_range_y = hi.y() - lo.y();
  m.position_range_z = hi.z() - lo.z();
  return m;
}

TEST(TransformationTrajectory, PresetsMoveAlongTheirAxesOnly) {
  const CameraFrame camera = tilted_camera();
  const Motion rot2d = measure(Transformation::rot2d, camera);
  EXPECT_LT(rot2d.max_off_axis, 1e-9);
  EXPECT_GT(rot2d.spin_about_z, 2.0);
  EXPECT_LT(rot2d.position_range_x + rot2d.position_range_y + rot2d.position_range_z, 1e-9);

  const Motion rot3d = measure(Transformation::rot3d, camera);
  EXPECT_LT(rot3d.max_off_axis, 1e-9);
  EXPECT_GT(rot3d.spin_in_plane, 2.0);

  const Motion scale = measure(Transformation::scale, camera);
  EXPECT_LT(scale.max_off_axis, 1e-9);
  EXPECT_GT(scale.position_range_z, 0.1);
  EXPECT_LT(scale.position_range_x + scale.position_range_y, 1e-9);

  const Motion transl = measure(Transformation::transl, camera);
  EXPECT_LT(transl.max_off_axis, 1e-9);
  EXPECT_GT(transl.position_range_x, 0.06);
  EXPECT_GT(transl.position_range_y, 0.04);
  EXPECT_LT(transl.position_range_z, 1e-9);

  const Motion mix = measure(Transformation::mix, camera);
  EXPECT_GT(mix.position_range_x, 0.04);
  EXPECT_GT(mix.position_range_z, 0.05);
  EXPECT_GT(mix.spin_about_z, 0.5);
  EXPECT_GT(mix.spin_in_plane, 0.5);
}

TEST(TransformationTrajectory, ScaleStaysBetweenNearAndFar) {
  const CameraFrame camera = tilted_camera();
  const TransformationOptions options;
  const SmoothTrajectory trajectory =
      make_transformation_trajectory(Transformation::scale, camera, options, 11);
  for (double t = 0.0; t <= options.duration_s; t += 0.05) {
    const double depth =
        (camera.world_from_camera.transpose() * (trajectory.sample(t).position - camera.position))
            .z();
    EXPECT_GE(depth, options.near - 1e-12);
    EXPECT_LE(depth, options.far + 1e-12);
  }
}

TEST(TransformationTrajectory, NamesRoundTripAndUnknownIsAnError) {
  for (Transformation t : all_transformations)
    EXPECT_EQ(parse_transformation(transformation_name(t)), t);
  EXPECT_THROW(parse_transformation("ROT4D"), Error);
}

TEST(ExplorationTargets, InTheWorkspaceWithBoundedWristRotationsAndDeterministic) {
  ExplorationOptions options;
  options.waypoints = 200;
  options.base_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const auto targets = make_exploration_targets(options, 9);
  const auto again = make_exploration_targets(options, 9);
  ASSERT_EQ(targets.size(), 200u);
  double previous_time = 0.0;
  Eigen::Vector3d previous = options.workspace.center();
  double max_roll = 0.0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const auto& w = targets[i];
    EXPECT_EQ(w.position, again[i].position);
    EXPECT_TRUE(options.workspace.contains(w.position));
    EXPECT_GE((w.position - previous).norm(), options.min_step);
    EXPECT_GE(w.time - previous_time, options.min_move_s - 1e-12);
    EXPECT_LE(w.time - previous_time, options.max_move_s + 1e-12);
    // The wrist rotation, in the hand frame, is within the ranges.
    const Eigen::AngleAxisd wrist(options.base_orientation.conjugate() * w.orientation);
    const Eigen::Vector3d r = wrist.axis() * wrist.angle();
    EXPECT_LE(r.norm(), options.wrist_range.norm() + 1e-9);
    max_roll = std::max(max_roll, std::abs(r.x()));
    previous = w.position;
    previous_time = w.time;
  }
  EXPECT_GT(max_roll, 1.0);  // the faces of the object are shown
  options.min_step = 1.0;
  EXPECT_THROW(make_exploration_targets(options, 9), Error);
}

}  // namespace
}  // namespace icub::sim
