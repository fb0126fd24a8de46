// Smooth random trajectories for the human demonstrator's object (human mode, paper §2.2) and
// the iCubWorld Transformations sequences (docs/datasets.md), plus the robot-mode exploration
// targets.
//
// A trajectory is a pose curve p(t), R(t), all from a seed:
//  - shape: uniform cubic B-splines (C², inside the convex hull of their control points) for the
//    position p(u) and a world-frame rotation vector r(u'): R = exp([r]×) R_base. With control
//    points inside a box, the whole curve stays inside it.
//  - timing: u(t) = S(t)/Δ_p and u'(t) = S(t)/Δ_r with S(t) = ∫ s(t) dt, where
//    s(t) ∈ [0, max_speed_factor] is a random speed profile shared by position and rotation —
//    constant levels joined by minimum-jerk transitions (C²), and pauses (s = 0) — so p(t) and
//    R(t) are C² with speed changes and stops. Δ_p, Δ_r (seconds per B-spline segment at s = 1)
//    are chosen so that |v| ≤ max_speed, |a| ≤ max_acceleration and |ω| ≤ max_angular_speed:
//    with D1 = max‖c_{i+1} − c_i‖, D2 = max‖c_{i+2} − 2c_{i+1} + c_i‖ and σ = max|ds/dt|,
//    |v| ≤ D1 s_max/Δ_p, |a| ≤ D2 s_max²/Δ_p² + D1 σ/Δ_p and |ω| ≤ D1_r s_max/Δ_r (‖J_l‖ ≤ 1).
//  - velocities are analytic: v = p_u u̇, ω = J_l(r) r_u u̇' (world frame; J_l is SO(3)'s left
//    Jacobian).
//
//   HumanTrajectoryOptions options;          // a volume 0.3–0.6 m in front of the eyes
//   options.volume = Eigen::AlignedBox3d(Eigen::Vector3d(-0.55, -0.15, 0.0), ...);
//   SmoothTrajectory trajectory = make_human_trajectory(options, /*seed=*/42);
//   TrajectorySample s = trajectory.sample(1.5);   // position, orientation, v, ω at t = 1.5 s
//
// Frames: positions and velocities are in the world frame; a CameraFrame uses OpenCV's camera
// axes (x right, y down, z along the optical axis) expressed in the world.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace icub::sim {

struct TrajectorySample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // world (m)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // world from object
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        // world (m/s)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // world (rad/s)
  double speed_factor = 0.0;                                        // s(t); 0 during a pause
};

// The speed profile s(t): levels held for a random time, joined by minimum-jerk transitions.
struct SpeedProfileOptions {
  double min_speed_factor = 0.4;   // slowest moving level (> 0)
  double max_speed_factor = 1.0;   // fastest level; the speed bounds hold at this level
  double min_hold_s = 0.8;         // shortest time a level is held (s)
  double max_hold_s = 2.5;         // longest time a level is held (s)
  double transition_s = 0.4;       // duration of a level change (s)
  double pause_probability = 0.2;  // chance that the next level is a pause (s = 0)
  double min_pause_s = 0.5;        // shortest pause (s)
  double max_pause_s = 1.5;        // longest pause (s)
  void check() const;              // throws icub::Error naming the bad field
};

// Common limits of every trajectory.
struct MotionLimits {
  double max_speed = 0.25;         // m/s, bound on |v|
  double max_acceleration = 1.0;   // m/s², bound on |a|
  double max_angular_speed = 1.5;  // rad/s, bound on |ω|
  double min_segment_s = 0.6;      // lower bound on Δ, so that close control points stay calm
  void check() const;
};

class SmoothTrajectory {
 public:
  // Pose and velocities at time t (clamped to [0, duration()]).
  TrajectorySample sample(double t) const;
  double duration() const { return duration_; }
  double position_segment_s() const { return position_delta_; }  // Δ of the position spline
  double rotation_segment_s() const { return rotation_delta_; }  // Δ of the rotation spline

  // Internal pieces, public so that the generators in trajectory.cpp can build them.
  struct SpeedPiece {
    double t0, t1, s0, s1, distance0;  // min-jerk from s0 to s1 over [t0, t1]; S(t0)
  };
  SmoothTrajectory(double duration, std::vector<SpeedPiece> speed, double position_delta,
                   double rotation_delta, Eigen::Matrix3Xd position_points,
                   Eigen::Matrix3Xd rotation_points, Eigen::Quaterniond base_orientation);

 private:
  double duration_;
  std::vector<SpeedPiece> speed_;
  double position_delta_, rotation_delta_;
  Eigen::Matrix3Xd position_points_;  // B-spline control points of the position
  Eigen::Matrix3Xd rotation_points_;  // B-spline control points of the rotation vector
  Eigen::Quaterniond base_;
};

// Human demonstrator: positions anywhere in `volume`, rotations about all axes. The default
// volume is in the iCub root frame (x backwards, y right, z up; docs/robot.md#frames): 0.3–0.6 m in
// front of the robot around eye height. The generator passes the volume of its scene.
struct HumanTrajectoryOptions {
  Eigen::AlignedBox3d volume{Eigen::Vector3d(-0.6, -0.15, 0.2), Eigen::Vector3d(-0.3, 0.15, 0.45)};
  Eigen::Vector3d max_rotation{3.14159, 1.2, 1.2};  // |r_x|, |r_y|, |r_z| bounds (rad), world axes
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();  // R at r = 0
  double duration_s = 20.0;  // length of the trajectory (s)
  MotionLimits limits;
  SpeedProfileOptions speed;
  void check() const;
};

SmoothTrajectory make_human_trajectory(const HumanTrajectoryOptions& options, std::uint64_t seed);

// iCubWorld Transformations sequences (the sets ROT2D, ROT3D, SCALE, TRANSL and MIX).
enum class Transformation {
  rot2d,   // rotation about the optical axis, fixed position
  rot3d,   // rotation about one axis in the image plane ("in depth"), fixed position
  scale,   // translation along the optical axis, fixed orientation
  transl,  // translation parallel to the image plane, fixed depth and orientation
  mix,     // all of them
};
std::string_view transformation_name(
    Transformation t);  // "ROT2D", "ROT3D", "SCALE", "TRANSL", "MIX"
Transformation parse_transformation(std::string_view name);  // inverse; icub::Error if unknown
constexpr Transformation all_transformations[] = {Transformation::rot2d, Transformation::rot3d,
                                                  Transformation::scale, Transformation::transl,
                                                  Transformation::mix};

struct CameraFrame {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // optical centre, world
  Eigen::Matrix3d world_from_camera = Eigen::Matrix3d::Identity();  // OpenCV camera axes
};

struct TransformationOptions {
  double distance = 0.45;  // object distance along the optical axis (m), all but SCALE
  double near = 0.32;      // SCALE (and MIX) depth range (m)
  double far = 0.6;
  double half_width = 0.10;    // TRANSL (and MIX) extent along camera x (m, ±)
  double half_height = 0.07;   // TRANSL (and MIX) extent along camera y (m, ±)
  double max_angle = 3.14159;  // ROT2D/ROT3D/MIX rotation bound per axis (rad, ±)
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();  // world from object
  double duration_s = 15.0;
  MotionLimits limits;
  SpeedProfileOptions speed;
  void check() const;
};

SmoothTrajectory make_transformation_trajectory(Transformation transformation,
                                                const CameraFrame& camera,
                                                const TransformationOptions& options,
                                                std::uint64_t seed);

// Robot mode: random hand targets in a workspace box with random wrist rotations, for the arm
// controller to reach one after the other.
struct ExplorationWaypoint {
  double time = 0.0;  // when the hand should arrive (s from the start)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // world (m)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // world from hand
};

struct ExplorationOptions {
  Eigen::AlignedBox3d workspace{Eigen::Vector3d(-0.35, 0.05, 0.0),
                                Eigen::Vector3d(-0.25, 0.25, 0.2)};
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();  // world from hand at rest
  Eigen::Vector3d wrist_range{1.5, 0.5, 0.5};  // |rotation-vector| bounds in the hand frame (rad)
  int waypoints = 10;                          // number of targets
  double min_step = 0.04;                      // smallest distance between consecutive targets (m)
  double min_move_s = 1.0;                     // time to reach a target: uniform in [min, max]
  double max_move_s = 2.0;
  void check() const;
};

std::vector<ExplorationWaypoint> make_exploration_targets(const ExplorationOptions& options,
                                                          std::uint64_t seed);

}  // namespace icub::sim
