// TabletopActor — the table-top actions (point, touch, push, grasp) of a TabletopSession, done
// with the arm controller (damped-least-squares IK over torso + arm,
// sim/control/arm_controller.hpp) and the hand controller (physical grasp,
// sim/control/hand_controller.hpp), and judged physically:
//   point — the ray from the palm centre through the index fingertip passes within 3 cm of the
//           target's centre of mass (after the arm has settled);
//   touch — a MuJoCo contact between a body of the hand (palm or fingers) and the target;
//   push  — the target moves ≥ 5 cm and every other object < 1 cm (measured after the arm is
//           back home and the scene has settled);
//   grasp — physical grasp (no weld): the target's lowest height over a 2 s hold window is ≥ 5 cm
//           above where it rested.
// The motions are PLANNED only from what the robot saw (ActionTarget: the candidate's 3-D
// estimate from depth and the table plane); the ground truth (object poses, contacts) is used
// only by the judges, and by the hand's contact sensing (a finger stops when it touches the
// grasped body, as the real hand's tactile skin would tell it). The nearer arm acts (right for
// targets at y < 0), except that a push takes the first of: inwards with the nearer arm, inwards
// with the other arm, forwards with the nearer arm, whose corridor is free of the other
// candidates and whose forearm path to the start point passes none of them (the first one if
// none is). Every action starts and ends at the home posture;
// afterwards every object that moved is put back where it stood (the teacher tidies the table), so
// the candidates stay valid.
//
//   TabletopActor actor(world);
//   ActionResult r = actor.perform(Action::grasp, target, others, "mug");
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/tabletop_session.hpp"
#include "sim/control/arm_controller.hpp"
#include "sim/control/hand_controller.hpp"
#include "sim/runtime/world.hpp"

namespace icub::scenarios {

// What the robot knows about an object, from its images.
struct ActionTarget {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // estimated centre (m)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    // estimated extent x, y, z (m)
  double table_height = 0;                           // the table plane's height (m)
};

struct TabletopActorOptions {
  double push_distance = 0.10;  // hand travel beyond first contact when pushing (m)
  double hold_s = 2.0;          // grasp hold window (s)
  double lift_m = 0.12;         // palm lift after grasping (m)
  double move_time = 1.2;       // duration of one arm motion (s)
  // The hand controller's weld fallback for grasps; needs the scene built with weld_fragments().
  bool grasp_weld = false;
};

// The inactive welds (one per free object and hand) the weld fallback switches on.
sim::MjcfFragment weld_fragments(const sim::BuiltScene& scene);
std::string weld_name(sim::Side side, const std::string& object_body);

class TabletopActor {
 public:
  explicit TabletopActor(sim::World& world, TabletopActorOptions options = {});
  ~TabletopActor();

  // Performs and judges the action on `target`; `others` are the other candidates (for choosing
  // a free push direction); `target_object` is the scene object the judges watch ("" fails).
  ActionResult perform(Action action, const ActionTarget& target,
                       const std::vector<ActionTarget>& others, const std::string& target_object);

 private:
  using StepHook = std::function<bool()>;  // called after every step; true stops early
  struct Motion;

  ActionResult point(sim::Side side, const ActionTarget& target, const std::string& object);
  ActionResult touch(sim::Side side, const ActionTarget& target, const std::string& object);
  ActionResult push(const ActionTarget& target, const std::vector<ActionTarget>& others,
                    const std::string& object);
  ActionResult grasp(sim::Side side, const ActionTarget& target, const std::string& object);

  // Moves the palm (torso + arm IK) over `duration`, then waits `settle` seconds.
  sim::ReachResult move_palm(sim::Side side, const Eigen::Vector3d& position,
                             const Eigen::Matrix3d& orientation, double duration, double settle,
                             const StepHook& hook = {});
  void go_home(double duration);
  // Steps the physics for `seconds`, updating the active controllers; a hook may stop early.
  bool advance(double seconds, const StepHook& hook = {});
  Eigen::Vector3d ready_point(sim::Side side) const;

  bool hand_touches(sim::Side side, int object_body) const;
  Eigen::Vector3d centre_of_mass(const std::string& object) const;
  void put_objects_back(const std::map<std::string, sim::Pose>& poses);

  sim::World& world_;
  TabletopActorOptions options_;
  std::unique_ptr<sim::ArmController> arm_;  // the motion in progress, if any
  std::unique_ptr<sim::HandController> hands_[2];
  bool hand_active_[2] = {false, false};
  std::map<std::string, double> home_;       // torso + arm joint targets at construction
  std::map<std::string, sim::Pose> before_;  // object poses when the current action began
};

// Orientation of a hand (columns: hand axes in the world) with the fingers along `fingers` and
// the palm facing `palm_normal` (orthogonalised). The iCub's hand frames are mirrored: the palm
// faces +z of the right hand frame and -z of the left one.
Eigen::Matrix3d hand_orientation(sim::Side side, const Eigen::Vector3d& fingers,
                                 const Eigen::Vector3d& palm_normal);

}  // namespace icub::scenarios
