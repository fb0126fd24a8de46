#include "exploration/robot_handover.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "sim/runtime/world.hpp"

namespace icub::sim::detail {

namespace {
constexpr double kTowardsWrist = 0.03;  // m, object centre from the palm centre along -x
constexpr double kPalmGap = 0.003;      // m, between the palm surface and the object
constexpr double kPi = 3.14159265358979323846;
}  // namespace

HandoverVariation draw_handover_variation(const Eigen::Vector3d& size, std::uint64_t seed) {
  // Uniform draws from mt19937_64's exactly specified stream (the standard distributions'
  // algorithms differ between libraries; the same seed must give the same bytes anywhere).
  std::mt19937_64 engine(seed);
  auto uniform = [&engine](double low, double high) {
    const double u = (static_cast<double>(engine()) + 0.5) / 18446744073709551616.0;
    return low + (high - low) * u;
  };
  HandoverVariation variation;
  variation.other_face = (engine() & 1u) != 0;
  variation.slant = uniform(-kMaxHandoverSlant, kMaxHandoverSlant);
  const double length = size.maxCoeff();
  const double reach = 0.5 * std::max(0.0, length - kFingerSpan);  // the fingers stay on it
  variation.slide = uniform(-0.5, 0.5) * reach;
  return variation;
}

Eigen::Isometry3d handover_grasp(const Eigen::Vector3d& size, const HandoverVariation& variation) {
  std::array<int, 3> axes{0, 1, 2};  // object axes, by increasing extent (stable for ties)
  std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return size[a] < size[b]; });
  Eigen::Matrix3d hand_from_object = Eigen::Matrix3d::Zero();  // columns: object axes in hand
  hand_from_object(2, axes[0]) = 1.0;                          // smallest: across the palm
  hand_from_object(0, axes[1]) = 1.0;                          // middle: along the fingers
  hand_from_object(1, axes[2]) = 1.0;  // largest: the fingers' wrapping axis
  if (hand_from_object.determinant() < 0.0) hand_from_object.col(axes[1]) *= -1.0;
  const Eigen::Vector3d centre_in_hand(-kTowardsWrist, 0.0, 0.5 * size[axes[0]] + kPalmGap);
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  grasp.linear() = hand_from_object;
  grasp.translation() = centre_in_hand - hand_from_object * box_centre(size);
  // Half a turn about the wrapping axis keeps the box where it was (turned about its own
  // centre) with its top where it was; the slant turns it about the palm's normal, the slide moves
  // it along the wrapping axis.
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
  if (variation.other_face)
    turn = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  turn = Eigen::AngleAxisd(variation.slant, Eigen::Vector3d::UnitZ()).toRotationMatrix() * turn;
  Eigen::Isometry3d about_centre = Eigen::Isometry3d::Identity();
  about_centre.linear() = turn;
  about_centre.translation() =
      centre_in_hand + variation.slide * Eigen::Vector3d::UnitY() - turn * centre_in_hand;
  return about_centre * grasp;
}

int clear_table_under(World& world, const Eigen::AlignedBox3d& workspace, const std::string& keep,
                      double margin, double spacing) {
  const TableSpec& table = world.spec().table;
  if (!table.enabled) return 0;
  const Eigen::Vector2d low = workspace.min().head<2>() - Eigen::Vector2d::Constant(margin);
  const Eigen::Vector2d high = workspace.max().head<2>() + Eigen::Vector2d::Constant(margin);
  auto under_hand = [&](const Eigen::Vector2d& p) {
    return (p.array() >= low.array()).all() && (p.array() <= high.array()).all();
  };
  std::vector<std::string> names;
  std::vector<Eigen::Vector2d> spots;
  for (const std::string& name : world.object_names()) {
    if (name == keep) continue;
    names.push_back(name);
    spots.push_back(world.object_pose(name).position.head<2>());
  }
  // Candidate spots: a 5 cm grid over the far half of the table, inside a 6 cm edge margin,
  // those nearest the table's middle line (y) first (a deterministic order).
  const Eigen::Vector2d centre = table.position, half = 0.5 * table.size;
  std::vector<Eigen::Vector2d> candidates;
  for (double x = centre.x(); x <= centre.x() + half.x() - 0.06 + 1e-9; x += 0.05)
    for (double y = centre.y() - half.y() + 0.06; y <= centre.y() + half.y() - 0.06 + 1e-9;
         y += 0.05)
      if (!under_hand({x, y})) candidates.emplace_back(x, y);
  std::stable_sort(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
    return std::abs(a.y() - centre.y()) < std::abs(b.y() - centre.y());
  });
  int moved = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    if (!under_hand(spots[i]) || !world.object(names[i]).free) continue;
    for (const Eigen::Vector2d& c : candidates) {
      const bool free_spot = std::all_of(spots.begin(), spots.end(),
                                         [&](const auto& s) { return (s - c).norm() >= spacing; });
      if (!free_spot) continue;
      Pose pose = world.object_pose(names[i]);
      pose.position.head<2>() = c;
      world.set_object_pose(names[i], pose);
      spots[i] = c;
      ++moved;
      break;
    }
  }
  world.forward();
  return moved;
}

}  // namespace icub::sim::detail
