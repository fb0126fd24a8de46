#include "sim/control/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "common/error.hpp"

namespace icub::sim {
namespace {

Error bad(const std::string& message, const std::string& field) {
  return usage_error(message, field);
}

// Minimum-jerk blend m(τ) = 10τ³ − 15τ⁴ + 6τ⁵ and its integral.
double blend(double tau) {
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}
double blend_integral(double tau) {
  const double t4 = tau * tau * tau * tau;
  return t4 * (2.5 + tau * (-3.0 + tau));
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// SO(3) left Jacobian: d/dt exp([r]×) = [J_l(r) ṙ]× exp([r]×).
Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& r) {
  const double theta = r.norm();
  const Eigen::Matrix3d K = skew(r);
  if (theta < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * K;
  return Eigen::Matrix3d::Identity() + (1.0 - std::cos(theta)) / (theta * theta) * K +
         (theta - std::sin(theta)) / (theta * theta * theta) * K * K;
}

Eigen::Quaterniond exp_quaternion(const Eigen::Vector3d& r) {
  const double theta = r.norm();
  if (theta < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(theta, r / theta));
}

// Uniform cubic B-spline value, first and second derivative at u ∈ [0, columns − 3].
struct SplinePoint {
  Eigen::Vector3d value, first, second;
};
SplinePoint evaluate_spline(const Eigen::Matrix3Xd& c, double u) {
  const int segments = int(c.cols()) - 3;
  u = std::clamp(u, 0.0, double(segments));
  const int i = std::min(int(std::floor(u)), segments - 1);
  const double t = u - i, t2 = t * t, t3 = t2 * t, m = 1.0 - t;
  const double b[4] = {m * m * m / 6.0, (3 * t3 - 6 * t2 + 4) / 6.0,
                       (-3 * t3 + 3 * t2 + 3 * t + 1) / 6.0, t3 / 6.0};
  const double d[4] = {-m * m / 2.0, (3 * t2 - 4 * t) / 2.0, (-3 * t2 + 2 * t + 1) / 2.0, t2 / 2.0};
  const double dd[4] = {m, 3 * t - 2, -3 * t + 1, t};
  SplinePoint p{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int k = 0; k < 4; ++k) {
    p.value += b[k] * c.col(i + k);
    p.first += d[k] * c.col(i + k);
    p.second += dd[k] * c.col(i + k);
  }
  return p;
}

double max_difference(const Eigen::Matrix3Xd& c, int order) {
  double worst = 0.0;
  for (int i = 0; i + order < c.cols(); ++i) {
    const Eigen::Vector3d diff = order == 1
                                     ? Eigen::Vector3d(c.col(i + 1) - c.col(i))
                                     : Eigen::Vector3d(c.col(i + 2) - 2 * c.col(i + 1) + c.col(i));
    worst = std::max(worst, diff.norm());
  }
  return worst;
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(engine_);
  }
  Eigen::Vector3d in_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return {uniform(lo.x(), hi.x()), uniform(lo.y(), hi.y()), uniform(lo.z(), hi.z())};
  }

 private:
  std::mt19937_64 engine_;  // fully specified by the standard: same seed, same numbers everywhere
};

std::vector<SmoothTrajectory::SpeedPiece> speed_profile(const SpeedProfileOptions& o,
                                                        double duration, Random& random) {
  std::vector<SmoothTrajectory::SpeedPiece> pieces;
  double t = 0.0, distance = 0.0;
  double level = random.uniform(o.min_speed_factor, o.max_speed_factor);
  auto add = [&](double length, double to) {
    pieces.push_back({t, t + length, level, to, distance});
    distance += length * (level + (to - level) * blend_integral(1.0));
    t += length;
    level = to;
  };
  while (t < duration) {
    add(level > 0.0 ? random.uniform(o.min_hold_s, o.max_hold_s)
                    : random.uniform(o.min_pause_s, o.max_pause_s),
        level);
    const bool pause = level > 0.0 && random.uniform(0.0, 1.0) < o.pause_probability;
    add(o.transition_s, pause ? 0.0 : random.uniform(o.min_speed_factor, o.max_speed_factor));
  }
  return pieces;
}

double total_distance(const std::vector<SmoothTrajectory::SpeedPiece>& pieces, double duration) {
  double d = 0.0;
  for (const auto& p : pieces) {
    if (p.t0 >= duration) break;
    const double length = p.t1 - p.t0, tau = std::min(1.0, (duration - p.t0) / length);
    d = p.distance0 + length * (p.s0 * tau + (p.s1 - p.s0) * blend_integral(tau));
  }
  return d;
}

// Draws control points until the spline covers the profile's distance at the Δ its own
// differences require (Δ only grows as points are added, so this terminates). The speed bound
// is `max_rate` (|v| or |ω|); the acceleration bound, if > 0, |a| ≤ max_acceleration.
template <typename Draw>
std::pair<Eigen::Matrix3Xd, double> fit_spline(double distance, double max_rate,
                                               double max_acceleration, double min_segment,
                                               const SpeedProfileOptions& speed, Random& random,
                                               Draw draw) {
  const double s_max = speed.max_speed_factor;
  const double sigma = 1.875 * s_max / speed.transition_s;  // max |ds/dt| (min-jerk peak rate)
  Eigen::Matrix3Xd points(3, 0);
  auto append = [&](int count) {
    const auto old = points.cols();
    points.conservativeResize(3, old + count);
    for (int i = 0; i < count; ++i) points.col(old + i) = draw(random);
  };
  append(6);
  for (;;) {
    const double d1 = max_difference(points, 1), d2 = max_difference(points, 2);
    double delta = std::max(min_segment, d1 * s_max / max_rate);
    if (max_acceleration > 0.0 && (d2 > 0.0 || d1 > 0.0)) {
      // Largest x = 1/Δ with d2 s² x² + d1 σ x ≤ a_max.
      const double a = d2 * s_max * s_max, b = d1 * sigma, c = max_acceleration;
      const double x = a > 0.0 ? (-b + std::sqrt(b * b + 4 * a * c)) / (2 * a) : c / b;
      delta = std::max(delta, 1.0 / x);
    }
    const int needed = int(std::ceil(distance / delta)) + 4;
    if (points.cols() >= needed) return {points, delta};
    append(needed - int(points.cols()));
  }
}

template <typename DrawPosition, typename DrawRotation>
SmoothTrajectory build(double duration, const MotionLimits& limits,
                       const SpeedProfileOptions& speed, Random& random, Eigen::Quaterniond base,
                       DrawPosition draw_position, DrawRotation draw_rotation) {
  auto pieces = speed_profile(speed, duration, random);
  const double distance = total_distance(pieces, duration);
  auto [positions, position_delta] = fit_spline(distance, limits.max_speed, limits.max_acceleration,
                                                limits.min_segment_s, speed, random, draw_position);
  auto [rotations, rotation_delta] = fit_spline(distance, limits.max_angular_speed, 0.0,
                                                limits.min_segment_s, speed, random, draw_rotation);
  return SmoothTrajectory(duration, std::move(pieces), position_delta, rotation_delta, positions,
                          rotations, base);
}

void check_limits_and_speed(const MotionLimits& limits, const SpeedProfileOptions& speed,
                            double duration, const std::string& owner) {
  if (!(duration > 0.0)) throw bad("must be > 0", owner + ".duration_s");
  limits.check();
  speed.check();
}

}  // namespace

void SpeedProfileOptions::check() const {
  const std::string f = "SpeedProfileOptions.";
  if (!(min_speed_factor > 0.0)) throw bad("must be > 0", f + "min_speed_factor");
  if (!(max_speed_factor >= min_speed_factor))
    throw bad("must be ≥ min_speed_factor", f + "max_speed_factor");
  if (!(min_hold_s > 0.0)) throw bad("must be > 0", f + "min_hold_s");
  if (!(max_hold_s >= min_hold_s)) throw bad("must be ≥ min_hold_s", f + "max_hold_s");
  if (!(transition_s > 0.0)) throw bad("must be > 0", f + "transition_s");
  if (!(pause_probability >= 0.0 && pause_probability <= 1.0))
    throw bad("must be in [0, 1]", f + "pause_probability");
  if (!(min_pause_s > 0.0)) throw bad("must be > 0", f + "min_pause_s");
  if (!(max_pause_s >= min_pause_s)) throw bad("must be ≥ min_pause_s", f + "max_pause_s");
}

void MotionLimits::check() const {
  const std::string f = "MotionLimits.";
  if (!(max_speed > 0.0)) throw bad("must be > 0", f + "max_speed");
  if (!(max_acceleration > 0.0)) throw bad("must be > 0", f + "max_acceleration");
  if (!(max_angular_speed > 0.0)) throw bad("must be > 0", f + "max_angular_speed");
  if (!(min_segment_s > 0.0)) throw bad("must be > 0", f + "min_segment_s");
}

void HumanTrajectoryOptions::check() const {
  if (volume.isEmpty())
    throw bad("min corner must not exceed max corner", "HumanTrajectoryOptions.volume");
  if (!(max_rotation.minCoeff() >= 0.0))
    throw bad("must be ≥ 0", "HumanTrajectoryOptions.max_rotation");
  check_limits_and_speed(limits, speed, duration_s, "HumanTrajectoryOptions");
}

void TransformationOptions::check() const {
  const std::string f = "TransformationOptions.";
  if (!(distance > 0.0)) throw bad("must be > 0", f + "distance");
  if (!(near > 0.0)) throw bad("must be > 0", f + "near");
  if (!(far > near)) throw bad("must be > near", f + "far");
  if (!(half_width >= 0.0)) throw bad("must be ≥ 0", f + "half_width");
  if (!(half_height >= 0.0)) throw bad("must be ≥ 0", f + "half_height");
  if (!(max_angle >= 0.0)) throw bad("must be ≥ 0", f + "max_angle");
  check_limits_and_speed(limits, speed, duration_s, "TransformationOptions");
}

void ExplorationOptions::check() const {
  const std::string f = "ExplorationOptions.";
  if (workspace.isEmpty()) throw bad("min corner must not exceed max corner", f + "workspace");
  if (!(wrist_range.minCoeff() >= 0.0)) throw bad("must be ≥ 0", f + "wrist_range");
  if (waypoints < 1) throw bad("must be ≥ 1", f + "waypoints");
  if (!(min_step >= 0.0)) throw bad("must be ≥ 0", f + "min_step");
  if (min_step > 0.25 * workspace.diagonal().norm())
    throw bad("must be at most a quarter of the workspace diagonal", f + "min_step");
  if (!(min_move_s > 0.0)) throw bad("must be > 0", f + "min_move_s");
  if (!(max_move_s >= min_move_s)) throw bad("must be ≥ min_move_s", f + "max_move_s");
}

SmoothTrajectory::SmoothTrajectory(double duration, std::vector<SpeedPiece> speed,
                                   double position_delta, double rotation_delta,
                                   Eigen::Matrix3Xd position_points,
                                   Eigen::Matrix3Xd rotation_points, Eigen::Quaterniond base)
    : duration_(duration),
      speed_(std::move(speed)),
      position_delta_(position_delta),
      rotation_delta_(rotation_delta),
      position_points_(std::move(position_points)),
      rotation_points_(std::move(rotation_points)),
      base_(base.normalized()) {}

TrajectorySample SmoothTrajectory::sample(double t) const {
  t = std::clamp(t, 0.0, duration_);
  auto piece = std::upper_bound(speed_.begin(), speed_.end(), t,
                                [](double time, const SpeedPiece& p) { return time < p.t1; });
  if (piece == speed_.end()) --piece;
  const double length = piece->t1 - piece->t0;
  const double tau = std::clamp((t - piece->t0) / length, 0.0, 1.0);
  const double ds = piece->s1 - piece->s0;
  const double s = piece->s0 + ds * blend(tau);
  const double distance = piece->distance0 + length * (piece->s0 * tau + ds * blend_integral(tau));
  const SplinePoint p = evaluate_spline(position_points_, distance / position_delta_);
  const SplinePoint r = evaluate_spline(rotation_points_, distance / rotation_delta_);
  TrajectorySample out;
  out.position = p.value;
  out.linear_velocity = p.first * (s / position_delta_);
  out.orientation = (exp_quaternion(r.value) * base_).normalized();
  out.angular_velocity = left_jacobian(r.value) * r.first * (s / rotation_delta_);
  out.speed_factor = s;
  return out;
}

SmoothTrajectory make_human_trajectory(const HumanTrajectoryOptions& options, std::uint64_t seed) {
  options.check();
  Random random(seed);
  const Eigen::Vector3d lo = options.volume.min(), hi = options.volume.max();
  const Eigen::Vector3d rot = options.max_rotation;
  return build(
      options.duration_s, options.limits, options.speed, random, options.base_orientation,
      [&](Random& g) { return g.in_box(lo, hi); }, [&](Random& g) { return g.in_box(-rot, rot); });
}

std::string_view transformation_name(Transformation t) {
  switch (t) {
    case Transformation::rot2d:
      return "ROT2D";
    case Transformation::rot3d:
      return "ROT3D";
    case Transformation::scale:
      return "SCALE";
    case Transformation::transl:
      return "TRANSL";
    case Transformation::mix:
      return "MIX";
  }
  return "?";
}

Transformation parse_transformation(std::string_view name) {
  for (Transformation t : all_transformations)
    if (transformation_name(t) == name) return t;
  throw usage_error("unknown transformation '" + std::string(name) +
                        "' (expected ROT2D, ROT3D, SCALE, TRANSL or MIX)",
                    "transformation");
}

SmoothTrajectory make_transformation_trajectory(Transformation transformation,
                                                const CameraFrame& camera,
                                                const TransformationOptions& options,
                                                std::uint64_t seed) {
  options.check();
  Random random(seed);
  const Eigen::Matrix3d& axes = camera.world_from_camera;
  const Eigen::Vector3d x = axes.col(0), y = axes.col(1), z = axes.col(2);
  const double a = options.max_angle;
  // ROT3D turns about one seeded axis in the image plane.
  const double phi = random.uniform(0.0, 2.0 * 3.14159265358979323846);
  const Eigen::Vector3d in_plane_axis = std::cos(phi) * x + std::sin(phi) * y;
  const Eigen::Vector3d centre = camera.position + options.distance * z;
  const bool moves =
      transformation != Transformation::rot2d && transformation != Transformation::rot3d;
  const bool turns =
      transformation != Transformation::scale && transformation != Transformation::transl;
  const bool lateral =
      transformation == Transformation::transl || transformation == Transformation::mix;
  const bool depth =
      transformation == Transformation::scale || transformation == Transformation::mix;
  auto draw_position = [&](Random& g) -> Eigen::Vector3d {
    if (!moves) return centre;
    const double d = depth ? g.uniform(options.near, options.far) : options.distance;
    const double dx = lateral ? g.uniform(-options.half_width, options.half_width) : 0.0;
    const double dy = lateral ? g.uniform(-options.half_height, options.half_height) : 0.0;
    return camera.position + d * z + dx * x + dy * y;
  };
  auto draw_rotation = [&](Random& g) -> Eigen::Vector3d {
    if (!turns) return Eigen::Vector3d::Zero();
    if (transformation == Transformation::rot2d) return g.uniform(-a, a) * z;
    if (transformation == Transformation::rot3d) return g.uniform(-a, a) * in_plane_axis;
    return axes * g.in_box(Eigen::Vector3d::Constant(-a), Eigen::Vector3d::Constant(a));
  };
  return build(options.duration_s, options.limits, options.speed, random, options.base_orientation,
               draw_position, draw_rotation);
}

std::vector<ExplorationWaypoint> make_exploration_targets(const ExplorationOptions& options,
                                                          std::uint64_t seed) {
  options.check();
  Random random(seed);
  std::vector<ExplorationWaypoint> targets;
  Eigen::Vector3d previous = options.workspace.center();
  double time = 0.0;
  for (int i = 0; i < options.waypoints; ++i) {
    Eigen::Vector3d position;
    do {  // every point has a corner ≥ half a diagonal away, so this ends
      position = random.in_box(options.workspace.min(), options.workspace.max());
    } while ((position - previous).norm() < options.min_step);
    const Eigen::Vector3d wrist = random.in_box(-options.wrist_range, options.wrist_range);
    time += random.uniform(options.min_move_s, options.max_move_s);
    targets.push_back(
        {time, position, (options.base_orientation * exp_quaternion(wrist)).normalized()});
    previous = position;
  }
  return targets;
}

}  // namespace icub::sim
