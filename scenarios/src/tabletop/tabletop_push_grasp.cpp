// TabletopActor's push and grasp (the motions, point and touch are in tabletop_actions.cpp).
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "tabletop/tabletop_action_geometry.hpp"
#include "tabletop/tabletop_actions.hpp"

namespace icub::scenarios {

using namespace tabletop_geometry;  // NOLINT: the actions' shared vocabulary

ActionResult TabletopActor::push(const ActionTarget& target,
                                 const std::vector<ActionTarget>& others,
                                 const std::string& object) {
  // The right hand pushes towards +y, the left towards -y (palm leading). Prefer the nearer arm;
  // take the other one when another candidate stands in the corridor the target would travel
  // through, where the hand comes down, or under the forearm on its way there.
  struct Way {
    sim::Side side;
    Eigen::Vector3d direction;  // where the target is pushed
  };
  const sim::Side nearer = target.centre.y() < 0 ? sim::Side::right : sim::Side::left;
  const sim::Side other = nearer == sim::Side::right ? sim::Side::left : sim::Side::right;
  const std::vector<Way> ways = {
      {nearer, inward(nearer)}, {other, inward(other)}, {nearer, Eigen::Vector3d::UnitX()}};
  // Blocked: another candidate stands in the corridor the target would sweep, or where the
  // hand comes down behind it.
  auto blocked = [&](const Way& way) {
    const Eigen::Vector3d across(-way.direction.y(), way.direction.x(), 0);
    const double depth = std::abs(target.size.dot(way.direction));
    for (const ActionTarget& o : others) {
      const Eigen::Vector3d d = o.centre - target.centre;
      const double lateral = std::abs(d.dot(across));
      const double along = d.dot(way.direction);
      const double width = 0.5 * (std::abs(target.size.dot(across)) + std::abs(o.size.dot(across)));
      const double o_depth = std::abs(o.size.dot(way.direction));
      if (lateral < width + 0.03 && along > -(0.5 * depth + 0.5 * o_depth + 0.1) &&
          along < 0.5 * (depth + o_depth) + options_.push_distance + 0.06)
        return true;
      // The forearm comes down to the hand's start point low over the table from the arm's
      // shoulder: another object within its last 25 cm before that point would be swept.
      const Eigen::Vector2d shoulder(0.0, way.side == sim::Side::right ? -0.15 : 0.15);
      const Eigen::Vector3d start = target.centre - way.direction * (0.5 * depth + 0.05);
      const Eigen::Vector2d hand(start.x(), start.y());
      const Eigen::Vector2d back = (shoulder - hand).normalized();
      const Eigen::Vector2d rel(o.centre.x() - hand.x(), o.centre.y() - hand.y());
      const double behind = rel.dot(back);
      const double off = std::abs(rel.x() * back.y() - rel.y() * back.x());
      if (behind > 0 && behind < 0.25 && off < 0.5 * std::max(o.size.x(), o.size.y()) + 0.05)
        return true;
    }
    return false;
  };
  Way way = ways.front();
  for (const Way& w : ways)
    if (!blocked(w)) {
      way = w;
      break;
    }
  const sim::Side side = way.side;
  const Eigen::Vector3d& dir = way.direction;
  // Palm facing the push direction; for a forward push the fingers point inwards.
  const bool forward = dir.x() > 0.5;
  const Eigen::Vector3d fingers =
      forward ? Eigen::Vector3d(inward(side) * std::cos(20 * kPi / 180) -
                                Eigen::Vector3d::UnitZ() * std::sin(20 * kPi / 180))
              : side_fingers();
  const Eigen::Matrix3d orientation = hand_orientation(side, fingers, dir);
  const double half = 0.5 * std::abs(target.size.dot(dir));
  Eigen::Vector3d start = target.centre - dir * (half + 0.05);
  if (!forward) start.x() += 0.01;
  start.z() = side_palm_height(target);
  const Eigen::Vector3d end = start + dir * (0.05 + options_.push_distance);
  move_palm(side, ready_point(side), orientation, options_.move_time, kSettle);
  move_palm(side, start + Eigen::Vector3d(0, 0, 0.1), orientation, options_.move_time, kSettle);
  move_palm(side, start, orientation, 0.8, kSettle);
  move_palm(side, end, orientation, 2.0, 0.3);
  move_palm(side, end + Eigen::Vector3d(0, 0, 0.12), orientation, options_.move_time, kSettle);
  move_palm(side, ready_point(side), orientation, options_.move_time, kSettle);
  go_home(options_.move_time);
  advance(0.5);  // let a rolling object come to rest before judging

  // Judge on the rested scene: the target's displacement and the largest of the others'.
  double moved = 0, others_max = 0;
  std::string worst;
  for (const auto& [name, pose] : before_) {
    const double d = (world_.object_pose(name).position - pose.position).norm();
    if (name == object) {
      moved = d;
    } else if (d >= others_max) {
      others_max = d;
      worst = name;
    }
  }
  ActionResult result;
  result.measured = moved;
  result.success = moved >= kMoveTarget && others_max < kMoveOthers;
  result.detail = side_name(side) + " hand pushed the target " +
                  (forward       ? "forward "
                   : dir.y() > 0 ? "to the left "
                                 : "to the right ") +
                  centimetres(moved) + " (≥ 5 cm); others ≤ " + centimetres(others_max) +
                  (worst.empty() ? "" : " (" + worst + ")") + " (< 1 cm)";
  return result;
}

ActionResult TabletopActor::grasp(sim::Side side, const ActionTarget& target,
                                  const std::string& object) {
  // Side grasp as in the hand controller's test: fingers forward, palm facing the target from
  // the arm's side, the target's centre a little towards the wrist from the palm centre.
  const Eigen::Vector3d out = -inward(side);
  // Level fingers, low on the object (as in the hand controller's grasp test).
  const Eigen::Matrix3d orientation = hand_orientation(side, Eigen::Vector3d::UnitX(), -out);
  const double half = 0.5 * target.size.y();
  Eigen::Vector3d palm = target.centre + out * (half + 0.005) + Eigen::Vector3d(0.03, 0, 0);
  palm.z() = target.table_height + std::clamp(0.5 * target.size.z(), 0.04, 0.06);
  const Eigen::Vector3d approach = palm + out * 0.06;
  const int body = world_.body_id(world_.object(object).body_name);
  const int k = static_cast<int>(side);
  const double rest_z = world_.object_pose(object).position.z();

  hands_[k]->open(world_.time());
  hand_active_[k] = true;
  move_palm(side, ready_point(side), orientation, options_.move_time, kSettle);
  move_palm(side, approach + Eigen::Vector3d(0, 0, 0.1), orientation, options_.move_time, kSettle);
  move_palm(side, approach, orientation, 0.8, 0.0);
  move_palm(side, palm, orientation, 1.0, 0.2);
  hands_[k]->grasp(body, world_.time());
  advance(1.2);
  const int fingers = hands_[k]->fingers_in_contact(world_.data());
  // The weld fallback holds only what the hand really touches. MuJoCo 2.2 keeps a weld's state
  // in mjModel; the World's model is not const-constructed, so the cast is well defined.
  const std::string weld = weld_name(side, world_.object(object).body_name);
  const bool welded = options_.grasp_weld && hand_touches(side, body);
  if (welded) hands_[k]->attach_weld(world_.mutable_model(), world_.data(), weld);
  move_palm(side, palm + Eigen::Vector3d(0, 0, options_.lift_m), orientation, 1.5, 0.2);
  // The hold window: the lowest lift over hold_s seconds.
  double lowest = INFINITY;
  advance(options_.hold_s, [&] {
    lowest = std::min(lowest, world_.object_pose(object).position.z() - rest_z);
    return false;
  });
  const bool holding = hands_[k]->holding(world_.data());
  // Put it down where it was, let go, leave.
  move_palm(side, palm + Eigen::Vector3d(0, 0, 0.005), orientation, 1.5, 0.2);
  hands_[k]->open(world_.time());
  advance(0.5);
  move_palm(side, approach, orientation, 0.8, 0.0);
  move_palm(side, approach + Eigen::Vector3d(0, 0, 0.1), orientation, 0.8, 0.0);
  move_palm(side, ready_point(side), orientation, options_.move_time, kSettle);
  go_home(options_.move_time);
  hand_active_[k] = false;

  ActionResult result;
  result.measured = lowest;
  result.success = lowest >= kLift;
  result.detail = side_name(side) + " hand (" + (welded ? "weld fallback" : "physical grasp") +
                  ", " + std::to_string(fingers) +
                  " fingers in contact) lifted the target at least " + centimetres(lowest) +
                  " over " + std::to_string(options_.hold_s).substr(0, 3) + " s (≥ 5 cm)" +
                  (holding ? "" : "; not holding at the end");
  return result;
}

}  // namespace icub::scenarios
