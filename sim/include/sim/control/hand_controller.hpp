// HandController — opens, closes and grasps with one iCub hand (thumb, index, middle and the
// coupled ring-little; joints in models/icub/generate_urdf.py).
//
// grasp(object) is a physical grasp: the thumb opposes (thumb_0), then every finger closes at
// `close_speed` until one of its links touches the object (MuJoCo contacts between the finger's
// collision geoms and any geom of the object's body), and then holds a target `squeeze` beyond
// the contact posture, so the position servo presses with about kp × squeeze; a finger that
// reaches its limit without contact stops there. The object stays in the hand by friction (the
// robot's collision geoms have condim 4, sim/model/robot_fragment.hpp).
//
// Fallback (explicit, off unless asked): a weld equality between the hand and the object,
// declared inactive in the scene (grasp_weld_fragment) and switched on at run time with
// attach_weld (MuJoCo 2.2 keeps eq_active and the weld's relative pose in mjModel, so it needs
// a mutable model). Use it only where a physical grasp is not the point of the experiment.
//
//   HandController hand(*model, robot, Side::right);
//   hand.grasp(object_body_id, data->time);
//   while (...) { hand.update(*model, *data, data->time); mj_step(model, data); }
//   bool held = hand.holding(*data);
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "sim/model/mjcf_fragment.hpp"
#include "sim/runtime/robot.hpp"

namespace icub::sim {

struct HandControllerOptions {
  double preshape_time = 0.3;  // thumb opposition / opening time [s]
  double close_speed = 2.0;    // finger closing speed while searching for contact [rad/s]
  double squeeze = 0.12;       // target beyond the contact posture [rad]
  double opposition = 1.45;    // thumb_0 angle while grasping [rad]
  void check() const;
};

class HandController {
 public:
  enum class Mode { idle, opening, closing, grasping };

  HandController(const mjModel& model, const Robot& robot, Side side,
                 HandControllerOptions options = {});

  void open(double t);
  void close(double t);  // closes fully, ignoring contacts
  void grasp(int object_body, double t);
  void update(const mjModel& model, mjData& data, double t);

  Mode mode() const { return mode_; }
  // Fingers (thumb, index, middle, ring-little) touching the object body of the last grasp().
  int fingers_in_contact(const mjData& data) const;
  // The thumb and at least one other finger touch the object.
  bool holding(const mjData& data) const;

  // Weld fallback: an inactive weld named `weld_name` between the hand body and `object_body`.
  static MjcfFragment grasp_weld_fragment(Side side, const std::string& object_body,
                                          const std::string& weld_name);
  // Activates the weld, keeping the object's current pose relative to the hand.
  void attach_weld(mjModel& model, const mjData& data, const std::string& weld_name) const;
  static void release_weld(mjModel& model, const std::string& weld_name);

 private:
  struct FingerChain {
    std::vector<std::string> joints;  // actuated flexion joints, base to tip
    std::vector<int> bodies;          // bodies of the finger (incl. coupled ones)
    bool stopped = false;
  };
  bool touches(const mjData& data, const FingerChain& finger) const;

  const mjModel* model_;
  const Robot* robot_;
  HandControllerOptions options_;
  std::string thumb_opposition_;
  std::vector<FingerChain> fingers_;  // thumb, index, middle, ring(+little)
  Mode mode_ = Mode::idle;
  double t0_ = 0.0;
  double last_t_ = 0.0;
  int object_body_ = -1;
  std::vector<std::vector<double>> start_;  // per finger, targets at the start of the motion
};

}  // namespace icub::sim
