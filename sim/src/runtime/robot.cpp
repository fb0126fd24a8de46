#include "sim/runtime/robot.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/model/robot_fragment.hpp"

namespace icub::sim {
namespace {

int require(const mjModel& m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(&m, type, name.c_str());
  if (id < 0) throw Error(std::string(what) + " missing from the model").field(name);
  return id;
}

}  // namespace

EyePans eye_pans(const EyeVersionVergence& a) {
  return {a.version + a.vergence / 2.0, a.version - a.vergence / 2.0};
}

EyeVersionVergence eye_version_vergence(const EyePans& p) {
  return {(p.left + p.right) / 2.0, p.left - p.right};
}

std::string side_prefix(Side side) {
  return side == Side::left ? "l" : "r";
}

std::string finger_name(Finger finger) {
  switch (finger) {
    case Finger::thumb:
      return "thumb";
    case Finger::index:
      return "index";
    case Finger::middle:
      return "middle";
    case Finger::ring:
      return "ring";
    case Finger::little:
      return "little";
  }
  return "thumb";
}

Robot::Robot(const mjModel& model) : model_(&model) {
  for (const auto& [group, names] : required_joint_groups()) {
    for (const auto& name : names) {
      JointIds ids;
      ids.joint = require(model, mjOBJ_JOINT, name, "joint");
      ids.qpos = model.jnt_qposadr[ids.joint];
      ids.dof = model.jnt_dofadr[ids.joint];
      ids.actuator = mj_name2id(&model, mjOBJ_ACTUATOR, name.c_str());
      joints_[name] = ids;
    }
  }
  root_body_ = require(model, mjOBJ_BODY, "root_link", "robot root body");
  for (int j = 0; j < model.njnt; ++j) {
    if (is_robot_body(model.jnt_bodyid[j]) && model.jnt_type[j] != mjJNT_FREE) {
      const int dofs = model.jnt_type[j] == mjJNT_BALL ? 3 : 1;
      for (int k = 0; k < dofs; ++k) robot_dofs_.push_back(model.jnt_dofadr[j] + k);
    }
  }
  left_eye_ = require(model, mjOBJ_CAMERA, kLeftEyeCamera, "camera");
  right_eye_ = require(model, mjOBJ_CAMERA, kRightEyeCamera, "camera");
  for (Side side : {Side::left, Side::right}) {
    const int s = side == Side::left ? 0 : 1;
    const std::string p = side_prefix(side);
    hand_site_[s] = require(model, mjOBJ_SITE, p + "_hand_dh_frame", "site");
    hand_body_[s] = require(model, mjOBJ_BODY, p + "_hand", "body");
    for (int f = 0; f < 5; ++f)
      fingertip_[s][f] = require(
          model, mjOBJ_SITE, p + "_hand_" + finger_name(static_cast<Finger>(f)) + "_tip", "site");
  }
}

const std::vector<std::string>& Robot::group(const std::string& group_name) const {
  return joint_group(group_name);
}

const Robot::JointIds& Robot::ids(const std::string& joint) const {
  const auto found = joints_.find(joint);
  if (found == joints_.end()) throw usage_error("not a joint the twin drives", "joint " + joint);
  return found->second;
}

int Robot::joint_id(const std::string& joint) const {
  return ids(joint).joint;
}
int Robot::qpos_address(const std::string& joint) const {
  return ids(joint).qpos;
}
int Robot::dof_address(const std::string& joint) const {
  return ids(joint).dof;
}
int Robot::actuator_id(const std::string& joint) const {
  return ids(joint).actuator;
}
double Robot::lower_limit(const std::string& joint) const {
  return model_->jnt_range[2 * ids(joint).joint];
}
double Robot::upper_limit(const std::string& joint) const {
  return model_->jnt_range[2 * ids(joint).joint + 1];
}
double Robot::clamp_to_limits(const std::string& joint, double value) const {
  return std::clamp(value, lower_limit(joint), upper_limit(joint));
}

double Robot::position(const mjData& data, const std::string& joint) const {
  return data.qpos[ids(joint).qpos];
}

std::vector<double> Robot::positions(const mjData& data, const std::string& group_name) const {
  std::vector<double> values;
  for (const auto& name : group(group_name)) values.push_back(position(data, name));
  return values;
}

double Robot::target(const mjData& data, const std::string& joint) const {
  const int a = ids(joint).actuator;
  return a >= 0 ? data.ctrl[a] : position(data, joint);
}

void Robot::set_target(mjData& data, const std::string& joint, double value) const {
  const int a = ids(joint).actuator;
  if (a >= 0) data.ctrl[a] = clamp_to_limits(joint, value);
}

void Robot::set_targets(mjData& data, const std::string& group_name,
                        const std::vector<double>& values) const {
  const auto& names = group(group_name);
  if (values.size() != names.size())
    throw usage_error("expected " + std::to_string(names.size()) + " values", group_name);
  for (size_t k = 0; k < names.size(); ++k) set_target(data, names[k], values[k]);
}

void Robot::set_position(mjData& data, const std::string& joint, double value) const {
  const JointIds& j = ids(joint);
  data.qpos[j.qpos] = clamp_to_limits(joint, value);
  data.qvel[j.dof] = 0.0;
  set_target(data, joint, value);
}

void Robot::hold_current_positions(mjData& data) const {
  for (const auto& [name, j] : joints_)
    if (j.actuator >= 0) data.ctrl[j.actuator] = clamp_to_limits(name, data.qpos[j.qpos]);
}

EyeVersionVergence Robot::eyes(const mjData& data) const {
  return eye_version_vergence({position(data, "l_eye_pan"), position(data, "r_eye_pan")});
}

int Robot::hand_site(Side side) const {
  return hand_site_[side == Side::left ? 0 : 1];
}
int Robot::hand_body(Side side) const {
  return hand_body_[side == Side::left ? 0 : 1];
}
int Robot::fingertip_site(Side side, Finger finger) const {
  return fingertip_[side == Side::left ? 0 : 1][static_cast<int>(finger)];
}

FramePose Robot::palm_pose(const mjData& data, Side side) const {
  const int site = hand_site(side);
  FramePose pose;
  pose.position = {data.site_xpos[3 * site], data.site_xpos[3 * site + 1],
                   data.site_xpos[3 * site + 2]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) pose.rotation(i, j) = data.site_xmat[9 * site + 3 * i + j];
  return pose;
}

bool Robot::is_robot_body(int body) const {
  for (int b = body; b > 0; b = model_->body_parentid[b])
    if (b == root_body_) return true;
  return false;
}

void Robot::compensate_gravity(const mjModel& model, mjData& data) const {
  for (int dof : robot_dofs_) data.qfrc_applied[dof] = data.qfrc_bias[dof];
  (void)model;
}

}  // namespace icub::sim
