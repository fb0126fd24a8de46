#include "sim/control/hand_controller.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "sim/control/minimum_jerk.hpp"

namespace icub::sim {

void HandControllerOptions::check() const {
  if (!(preshape_time > 0.0))
    throw usage_error("must be positive", "HandControllerOptions.preshape_time");
  if (!(close_speed > 0.0))
    throw usage_error("must be positive", "HandControllerOptions.close_speed");
  if (!(squeeze >= 0.0)) throw usage_error("must be >= 0", "HandControllerOptions.squeeze");
  if (!std::isfinite(opposition))
    throw usage_error("must be finite", "HandControllerOptions.opposition");
}

HandController::HandController(const mjModel& model, const Robot& robot, Side side,
                               HandControllerOptions options)
    : model_(&model), robot_(&robot), options_(options) {
  options_.check();
  const std::string p = side_prefix(side) + "_hand_";
  thumb_opposition_ = p + "thumb_0";
  auto body_of = [&](const std::string& joint) { return model.jnt_bodyid[robot.joint_id(joint)]; };
  fingers_ = {
      {{p + "thumb_1", p + "thumb_2"},
       {body_of(p + "thumb_0"), body_of(p + "thumb_1"), body_of(p + "thumb_2")}},
      {{p + "index_1", p + "index_2"}, {body_of(p + "index_1"), body_of(p + "index_2")}},
      {{p + "middle_1", p + "middle_2"}, {body_of(p + "middle_1"), body_of(p + "middle_2")}},
      {{p + "ring_1", p + "ring_2"},
       {body_of(p + "ring_1"), body_of(p + "ring_2"), body_of(p + "little_1"),
        body_of(p + "little_2")}},
  };
}

void HandController::open(double t) {
  mode_ = Mode::opening;
  t0_ = t;
  start_.clear();
}

void HandController::close(double t) {
  mode_ = Mode::closing;
  t0_ = t;
  last_t_ = t;
  object_body_ = -1;
  for (auto& f : fingers_) f.stopped = false;
}

void HandController::grasp(int object_body, double t) {
  if (object_body <= 0 || object_body >= model_->nbody)
    throw usage_error("object body id out of range", "HandController.grasp object_body");
  mode_ = Mode::grasping;
  t0_ = t;
  last_t_ = t;
  object_body_ = object_body;
  for (auto& f : fingers_) f.stopped = false;
}

bool HandController::touches(const mjData& data, const FingerChain& finger) const {
  if (object_body_ < 0) return false;
  for (int c = 0; c < data.ncon; ++c) {
    const int b1 = model_->geom_bodyid[data.contact[c].geom1];
    const int b2 = model_->geom_bodyid[data.contact[c].geom2];
    const bool one =
        std::find(finger.bodies.begin(), finger.bodies.end(), b1) != finger.bodies.end();
    const bool two =
        std::find(finger.bodies.begin(), finger.bodies.end(), b2) != finger.bodies.end();
    if ((one && b2 == object_body_) || (two && b1 == object_body_)) return true;
  }
  return false;
}

void HandController::update(const mjModel& model, mjData& data, double t) {
  (void)model;
  const double dt = std::max(0.0, t - last_t_);
  last_t_ = t;
  switch (mode_) {
    case Mode::idle:
      return;
    case Mode::opening: {
      if (start_.empty()) {
        start_.push_back({robot_->target(data, thumb_opposition_)});
        for (const auto& f : fingers_) {
          std::vector<double> s;
          for (const auto& j : f.joints) s.push_back(robot_->target(data, j));
          start_.push_back(s);
        }
      }
      const double s = minimum_jerk(t - t0_, options_.preshape_time);
      robot_->set_target(data, thumb_opposition_, start_[0][0] * (1.0 - s));
      for (size_t f = 0; f < fingers_.size(); ++f)
        for (size_t k = 0; k < fingers_[f].joints.size(); ++k)
          robot_->set_target(data, fingers_[f].joints[k], start_[f + 1][k] * (1.0 - s));
      return;
    }
    case Mode::closing:
    case Mode::grasping: {
      const double opposition =
          mode_ == Mode::grasping ? options_.opposition : robot_->upper_limit(thumb_opposition_);
      robot_->set_target(data, thumb_opposition_, opposition);
      if (t - t0_ < options_.preshape_time) return;  // let the thumb oppose first
      for (auto& f : fingers_) {
        if (!f.stopped && mode_ == Mode::grasping && touches(data, f)) {
          f.stopped = true;
          for (const auto& j : f.joints)
            robot_->set_target(data, j, robot_->position(data, j) + options_.squeeze);
        }
        if (f.stopped) continue;
        for (const auto& j : f.joints)
          robot_->set_target(data, j, robot_->target(data, j) + options_.close_speed * dt);
      }
      return;
    }
  }
}

int HandController::fingers_in_contact(const mjData& data) const {
  int n = 0;
  for (const auto& f : fingers_) n += touches(data, f) ? 1 : 0;
  return n;
}

bool HandController::holding(const mjData& data) const {
  return touches(data, fingers_[0]) && fingers_in_contact(data) >= 2;
}

MjcfFragment HandController::grasp_weld_fragment(Side side, const std::string& object_body,
                                                 const std::string& weld_name) {
  MjcfFragment f;
  f.equalities = "  <weld name=\"" + weld_name + "\" body1=\"" + side_prefix(side) +
                 "_hand\" body2=\"" + object_body + "\" active=\"false\"/>\n";
  return f;
}

void HandController::attach_weld(mjModel& model, const mjData& data,
                                 const std::string& weld_name) const {
  const int eq = mj_name2id(&model, mjOBJ_EQUALITY, weld_name.c_str());
  if (eq < 0 || model.eq_type[eq] != mjEQ_WELD)
    throw usage_error("no weld equality of that name in the model", "weld " + weld_name);
  const int b1 = model.eq_obj1id[eq], b2 = model.eq_obj2id[eq];
  // eq_data of a weld (MuJoCo 2.2): anchor[3], relative pose of body2 in body1 (pos[3],
  // quat[4]), torque scale[1].
  mjtNum* d = model.eq_data + mjNEQDATA * eq;
  mjtNum q1_inv[4], dp[3], rel_pos[3], rel_quat[4];
  mju_negQuat(q1_inv, data.xquat + 4 * b1);
  mju_sub3(dp, data.xpos + 3 * b2, data.xpos + 3 * b1);
  mju_rotVecQuat(rel_pos, dp, q1_inv);
  mju_mulQuat(rel_quat, q1_inv, data.xquat + 4 * b2);
  d[0] = d[1] = d[2] = 0.0;
  mju_copy3(d + 3, rel_pos);
  mju_copy4(d + 6, rel_quat);
  d[10] = 1.0;
  model.eq_active[eq] = 1;
}

void HandController::release_weld(mjModel& model, const std::string& weld_name) {
  const int eq = mj_name2id(&model, mjOBJ_EQUALITY, weld_name.c_str());
  if (eq < 0) throw usage_error("no equality of that name in the model", "weld " + weld_name);
  model.eq_active[eq] = 0;
}

}  // namespace icub::sim
