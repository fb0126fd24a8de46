#include "tabletop/tabletop_actions.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "sim/control/minimum_jerk.hpp"
#include "tabletop/tabletop_action_geometry.hpp"

namespace icub::scenarios {
using namespace tabletop_geometry;  // NOLINT: the actions' shared vocabulary

std::string weld_name(sim::Side side, const std::string& object_body) {
  return "tabletop_weld_" + side_name(side) + "_" + object_body;
}

sim::MjcfFragment weld_fragments(const sim::BuiltScene& scene) {
  sim::MjcfFragment all;
  for (const sim::PlacedObject& object : scene.objects)
    if (object.free)
      for (sim::Side side : {sim::Side::left, sim::Side::right})
        all.append(sim::HandController::grasp_weld_fragment(side, object.body_name,
                                                            weld_name(side, object.body_name)));
  return all;
}

Eigen::Matrix3d hand_orientation(sim::Side side, const Eigen::Vector3d& fingers,
                                 const Eigen::Vector3d& palm_normal) {
  const Eigen::Vector3d x = fingers.normalized();
  Eigen::Vector3d z = (palm_normal - palm_normal.dot(x) * x).normalized();
  if (side == sim::Side::left) z = -z;
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

TabletopActor::TabletopActor(sim::World& world, TabletopActorOptions options)
    : world_(world), options_(options) {
  if (world.robot() == nullptr) throw Error("the table-top actions need a robot in the scene");
  const sim::Robot& robot = *world.robot();
  sim::HandControllerOptions hand_options;
  hand_options.squeeze = 0.25;  // twice the default: a 0.3 kg mug slipped out of the default grip
  for (sim::Side side : {sim::Side::left, sim::Side::right})
    hands_[static_cast<int>(side)] =
        std::make_unique<sim::HandController>(world.model(), robot, side, hand_options);
  // Home: both forearms raised, the hands at the ready points above the table's height. With
  // the arms hanging (the scene's reset posture) a torso lean for one arm's reach drove the other
  // hand into the table's edge, where it stayed caught.
  for (sim::Side side : {sim::Side::left, sim::Side::right}) {
    sim::ArmControllerOptions arm_options;
    arm_options.trajectory_time = 1.0;
    sim::ArmController arm(world.model(), robot, side, arm_options);
    arm.reach(world.data(), ready_point(side), std::nullopt, world.time());
    const double end = world.time() + 1.3;
    while (world.time() < end) {
      arm.update(world.model(), world.data(), world.time());
      world.step();
    }
  }
  for (const char* group : {"torso", "left_arm", "right_arm"})
    for (const auto& joint : robot.group(group)) home_[joint] = robot.target(world.data(), joint);
}

TabletopActor::~TabletopActor() = default;

bool TabletopActor::advance(double seconds, const StepHook& hook) {
  const double end = world_.time() + seconds;
  while (world_.time() < end) {
    const double t = world_.time();
    if (arm_) arm_->update(world_.model(), world_.data(), t);
    for (int k = 0; k < 2; ++k)
      if (hand_active_[k]) hands_[k]->update(world_.model(), world_.data(), t);
    world_.step();
    if (hook && hook()) return true;
  }
  return false;
}

sim::ReachResult TabletopActor::move_palm(sim::Side side, const Eigen::Vector3d& position,
                                          const Eigen::Matrix3d& orientation, double duration,
                                          double settle, const StepHook& hook) {
  sim::ArmControllerOptions arm_options;
  arm_options.use_torso = true;  // the table's far half is out of the arm's reach otherwise
  arm_options.trajectory_time = duration;
  arm_ = std::make_unique<sim::ArmController>(world_.model(), *world_.robot(), side, arm_options);
  sim::ReachResult result = arm_->reach(world_.data(), position, orientation, world_.time());
  const bool stopped = advance(duration + settle, hook);
  if (stopped) {
    arm_.reset();
    world_.robot()->hold_current_positions(world_.data());  // stop where the hook fired
  }
  return result;
}

void TabletopActor::go_home(double duration) {
  arm_.reset();
  const sim::Robot& robot = *world_.robot();
  std::map<std::string, double> start;
  for (const auto& [joint, _] : home_) start[joint] = robot.target(world_.data(), joint);
  const double t0 = world_.time();
  while (world_.time() < t0 + duration + 0.3) {
    const double s = sim::minimum_jerk(world_.time() - t0, duration);
    for (const auto& [joint, goal] : home_)
      robot.set_target(world_.data(), joint, start[joint] + s * (goal - start[joint]));
    for (int k = 0; k < 2; ++k)
      if (hand_active_[k]) hands_[k]->update(world_.model(), world_.data(), world_.time());
    world_.step();
  }
}

// Above the table's near edge, on the arm's side: every reach starts and ends here, so the hand
// rises from its hanging home posture behind the table instead of sweeping through it.
Eigen::Vector3d TabletopActor::ready_point(sim::Side side) const {
  const double sign = side == sim::Side::right ? -1.0 : 1.0;
  return {0.05, sign * 0.25, world_.spec().table.height + 0.25};
}

bool TabletopActor::hand_touches(sim::Side side, int object_body) const {
  const mjModel& m = world_.model();
  const mjData& d = world_.data();
  const int hand = world_.robot()->hand_body(side);
  auto in_hand = [&](int body) {
    for (; body > 0; body = m.body_parentid[body])
      if (body == hand) return true;
    return false;
  };
  for (int i = 0; i < d.ncon; ++i) {
    const int a = m.geom_bodyid[d.contact[i].geom1], b = m.geom_bodyid[d.contact[i].geom2];
    if ((a == object_body && in_hand(b)) || (b == object_body && in_hand(a))) return true;
  }
  return false;
}

Eigen::Vector3d TabletopActor::centre_of_mass(const std::string& object) const {
  const int body = world_.body_id(world_.object(object).body_name);
  return Eigen::Vector3d(world_.data().subtree_com + 3 * body);
}

void TabletopActor::put_objects_back(const std::map<std::string, sim::Pose>& poses) {
  for (const auto& [name, pose] : poses)
    if ((world_.object_pose(name).position - pose.position).norm() > 1e-4)
      world_.set_object_pose(name, pose);
  world_.forward();
  advance(0.3);
}

ActionResult TabletopActor::perform(Action action, const ActionTarget& target,
                                    const std::vector<ActionTarget>& others,
                                    const std::string& target_object) {
  ActionResult result;
  result.action = action;
  if (target_object.empty()) {
    result.detail = "the candidate is no scene object; nothing to judge";
    return result;
  }
  before_.clear();
  for (const auto& name : world_.object_names()) before_[name] = world_.object_pose(name);
  const double t0 = world_.time();
  const sim::Side side = target.centre.y() < 0 ? sim::Side::right : sim::Side::left;
  switch (action) {
    case Action::point:
      result = point(side, target, target_object);
      break;
    case Action::touch:
      result = touch(side, target, target_object);
      break;
    case Action::push:
      result = push(target, others, target_object);
      break;
    case Action::grasp:
      result = grasp(side, target, target_object);
      break;
  }
  result.action = action;
  result.duration_s = world_.time() - t0;
  put_objects_back(before_);
  return result;
}

ActionResult TabletopActor::point(sim::Side side, const ActionTarget& target,
                                  const std::string& object) {
  const sim::Robot& robot = *world_.robot();
  // Fingers towards the target from the arm's side, sloping down 30°, palm down.
  const Eigen::Vector3d shoulder(0.0, side == sim::Side::right ? -0.15 : 0.15, 0.0);
  Eigen::Vector3d horizontal = target.centre - shoulder;
  horizontal.z() = 0;
  const Eigen::Vector3d direction =
      (horizontal.normalized() * std::cos(kPi / 6) - Eigen::Vector3d::UnitZ() * std::sin(kPi / 6))
          .normalized();
  const Eigen::Matrix3d orientation = hand_orientation(side, direction, -Eigen::Vector3d::UnitZ());
  // Aim the palm→index-tip ray (not the hand axis) at the target: solve, measure the miss of
  // the ray in the solved posture, shift the palm by it, solve again.
  Eigen::Vector3d palm = target.centre - 0.18 * direction;
  sim::ArmControllerOptions arm_options;
  arm_options.use_torso = true;
  sim::ArmController planner(world_.model(), robot, side, arm_options);
  sim::DataPtr scratch = sim::make_data(world_.model());
  const int tip = robot.fingertip_site(side, sim::Finger::index);
  const int palm_site = robot.hand_site(side);
  auto ray_in = [&](const mjData& d, Eigen::Vector3d* origin, Eigen::Vector3d* dir) {
    const Eigen::Vector3d p(d.site_xpos + 3 * palm_site), q(d.site_xpos + 3 * tip);
    *origin = q;
    *dir = (q - p).normalized();
  };
  for (int it = 0; it < 3; ++it) {
    const sim::ReachResult r = planner.solve(world_.data(), palm, orientation);
    std::copy(world_.data().qpos, world_.data().qpos + world_.model().nq, scratch->qpos);
    for (size_t k = 0; k < r.joints.size(); ++k)
      scratch->qpos[robot.qpos_address(r.joints[k])] = r.solution[k];
    mj_kinematics(&world_.model(), scratch.get());
    Eigen::Vector3d origin, dir;
    ray_in(*scratch, &origin, &dir);
    const Eigen::Vector3d to = target.centre - origin;
    palm += to - to.dot(dir) * dir;
  }
  move_palm(side, ready_point(side), orientation, options_.move_time, kSettle);
  const sim::ReachResult reach = move_palm(side, palm, orientation, options_.move_time, 0.4);
  world_.forward();
  Eigen::Vector3d origin, dir;
  ray_in(world_.data(), &origin, &dir);
  const Eigen::Vector3d to = centre_of_mass(object) - origin;
  const double along = to.dot(dir);
  const double miss = along > 0 ? (to - along * dir).norm() : to.norm();
  ActionResult result;
  result.measured = miss;
  result.success = miss <= kPointTolerance;
  result.detail = side_name(side) + " index ray passes " + centimetres(miss) +
                  " from the target's centre (limit 3 cm; IK residual " +
                  centimetres(reach.position_residual) + ")";
  move_palm(side, ready_point(side), orientation, options_.move_time, kSettle);
  go_home(options_.move_time);
  return result;
}

ActionResult TabletopActor::touch(sim::Side side, const ActionTarget& target,
                                  const std::string& object) {
  // From the arm's side, palm facing the target, fingers forward; slowly in until contact.
  const Eigen::Vector3d out = -inward(side);
  const Eigen::Matrix3d orientation = hand_orientation(side, side_fingers(), -out);
  const double half = 0.5 * target.size.y();
  Eigen::Vector3d start = target.centre + out * (half + 0.06) + Eigen::Vector3d(0.02, 0, 0);
  start.z() = side_palm_height(target);
  const Eigen::Vector3d end = start - out * 0.10;  // 4 cm into the object's estimated box
  const int body = world_.body_id(world_.object(object).body_name);
  bool touched = false;
  const StepHook contact = [&] { return touched = touched || hand_touches(side, body); };
  move_palm(side, ready_point(side), orientation, options_.move_time, kSettle, contact);
  if (!touched)
    move_palm(side, start + Eigen::Vector3d(0, 0, 0.1), orientation, options_.move_time, kSettle,
              contact);
  if (!touched) move_palm(side, start, orientation, 0.8, 0.0, contact);
  if (!touched) move_palm(side, end, orientation, 1.5, 0.2, contact);
  ActionResult result;
  result.success = touched;
  result.measured = touched ? 1 : 0;
  result.detail =
      side_name(side) + (touched ? " hand touched the target" : " hand did not touch the target");
  move_palm(side, start + Eigen::Vector3d(0, 0, 0.1), orientation, options_.move_time, kSettle);
  move_palm(side, ready_point(side), orientation, options_.move_time, kSettle);
  go_home(options_.move_time);
  return result;
}

}  // namespace icub::scenarios
