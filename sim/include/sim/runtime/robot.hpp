// Robot — the robot's joints, eyes and hands in a compiled MuJoCo model, by official iCub names.
//
// A view over an mjModel built from robot_fragment (sim/model/robot_fragment.hpp): it resolves
// names to ids once, then reads and writes an mjData passed to each call (model vs state: one Robot
// serves any number of mjData). Joint groups are those of required_joint_groups(): torso, head,
// eyes, left_arm, right_arm, left_hand, right_hand. Targets are the position actuators' ctrl,
// clipped to the joint limits; followers of a coupling (the little fingers) have no actuator.
//
// Eyes (docs/robot.md#head-and-eyes): the real robot drives them as version, vergence and tilt,
// with
//   left pan = version + vergence / 2,   right pan = version - vergence / 2,
// positive pan turning the gaze to the robot's right; `eye_pans` and `eye_version_vergence`
// convert both ways.
//
// Gravity: like the real iCub's torque-level gravity compensation, `compensate_gravity` writes
// the robot's bias forces (gravity + Coriolis, qfrc_bias of the last step) into qfrc_applied, so
// the position servos track their targets without a gravity sag. Call it before each mj_step.
//
//   Robot robot(*model);
//   robot.set_targets(*data, "right_arm", {-0.5, 0.4, 0.0, 1.2, 0.0, 0.0, 0.0});
//   robot.compensate_gravity(*model, *data);  mj_step(model, data);
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <string>
#include <unordered_map>
#include <vector>

namespace icub::sim {

enum class Side { left, right };
enum class Finger { thumb, index, middle, ring, little };

struct EyeVersionVergence {
  double version = 0.0;   // [rad]
  double vergence = 0.0;  // [rad], >= 0 when converging
};
struct EyePans {
  double left = 0.0;   // l_eye_pan [rad]
  double right = 0.0;  // r_eye_pan [rad]
};
EyePans eye_pans(const EyeVersionVergence& angles);
EyeVersionVergence eye_version_vergence(const EyePans& pans);

struct FramePose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // world [m]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: frame axes in world
};

class Robot {
 public:
  // Throws icub::Error naming the first joint, actuator, camera or site the model lacks.
  explicit Robot(const mjModel& model);

  const mjModel& model() const { return *model_; }
  const std::vector<std::string>& group(const std::string& group_name) const;

  int joint_id(const std::string& joint) const;
  int qpos_address(const std::string& joint) const;
  int dof_address(const std::string& joint) const;
  int actuator_id(const std::string& joint) const;  // -1 for a coupled follower
  double lower_limit(const std::string& joint) const;
  double upper_limit(const std::string& joint) const;
  double clamp_to_limits(const std::string& joint, double value) const;

  double position(const mjData& data, const std::string& joint) const;
  std::vector<double> positions(const mjData& data, const std::string& group_name) const;
  double target(const mjData& data, const std::string& joint) const;
  // Writes ctrl (clipped to the limits); a follower's target is ignored.
  void set_target(mjData& data, const std::string& joint, double value) const;
  void set_targets(mjData& data, const std::string& group_name,
                   const std::vector<double>& values) const;
  // Sets qpos (and the target, zero velocity) directly: for resets and tests.
  void set_position(mjData& data, const std::string& joint, double value) const;
  // Targets := current positions for every actuated joint (hold still).
  void hold_current_positions(mjData& data) const;

  EyeVersionVergence eyes(const mjData& data) const;
  int eye_camera(Side side) const { return side == Side::left ? left_eye_ : right_eye_; }

  int hand_site(Side side) const;  // the hand DH frame (palm centre), a site
  int fingertip_site(Side side, Finger finger) const;
  int hand_body(Side side) const;  // the body carrying the palm (l_hand / r_hand)
  FramePose palm_pose(const mjData& data, Side side) const;
  // True when geom `geom` belongs to the robot (its body is in the robot's subtree).
  bool is_robot_body(int body) const;

  void compensate_gravity(const mjModel& model, mjData& data) const;

 private:
  struct JointIds {
    int joint = -1, qpos = -1, dof = -1, actuator = -1;
  };
  const JointIds& ids(const std::string& joint) const;

  const mjModel* model_;
  std::unordered_map<std::string, JointIds> joints_;
  std::vector<int> robot_dofs_;
  int root_body_ = -1;
  int left_eye_ = -1, right_eye_ = -1;
  int hand_site_[2] = {-1, -1};
  int hand_body_[2] = {-1, -1};
  int fingertip_[2][5] = {{-1, -1, -1, -1, -1}, {-1, -1, -1, -1, -1}};
};

std::string side_prefix(Side side);      // "l" or "r"
std::string finger_name(Finger finger);  // "thumb", "index", ...

}  // namespace icub::sim
