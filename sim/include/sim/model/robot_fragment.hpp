// robot_fragment — the MuJoCo model of the robot, generated from its RobotDescription.
//
// MuJoCo's own URDF importer drops visuals, cameras and frames (docs/robot.md#mujoco-22), so the
// twin writes the MJCF itself from the urdfdom tree: one body per link (fixed links become
// jointless bodies, or sites when they are empty frames such as r_hand_dh_frame and fingertips),
// hinge joints with limits, damping and armature, the URDF inertials, visual geoms (group 1, no
// contacts) and collision geoms (group 3; contype 2 / conaffinity 1: they touch the table and
// objects but never each other, so the robot's links do not fight), a position actuator per driven
// joint (named as the joint), the ring-little coupling as joint equalities, and one camera per eye.
//
// Eye cameras: `left_eye` / `right_eye`, at the eye DH end frames (z = optical axis, x right,
// y down: docs/robot.md#frames), turned by pi about x because MuJoCo cameras look along -z with +y
// up. MuJoCo 2.2 cameras are pinholes with a vertical field of view and a centred principal point,
// so fovy = 2 atan(H / (2 fy)) with square pixels (fx = fy) and cx = W/2, cy = H/2 (see
// perception/camera_model.hpp). The real iCub's fx = fy ≈ 219 px at 320×240 is the default
// (docs/robot.md#eye-cameras).
//
// The fragment writes angles in RADIANS: the composed document must declare
// `robot_compiler_settings()` (<compiler angle="radian"/>) in its header. For physical grasps,
// add kRobotGraspOptions to the document's <option> element: MuJoCo's default soft friction
// (impratio 1) lets a squeezed object creep out of the fingers; impratio 10 holds it
// (docs/tuning.md#grasp-physics).
//
//   auto description = load_robot_description(default_robot_urdf_path());
//   MjcfFragment robot = robot_fragment(description, RobotModelOptions{});
//   std::string xml = compose_document(robot, "twin", robot_compiler_settings());
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "sim/model/mjcf_fragment.hpp"
#include "sim/model/robot_description.hpp"

namespace icub::sim {

// Servo and joint dynamics of one joint group. The position servo is torque = kp (target - q)
// clipped to ±force_limit; joint damping d caps the speed at force_limit / d when saturated.
struct JointGains {
  double kp = 100.0;          // position gain [N m / rad]
  double damping = 5.0;       // joint viscous damping [N m s / rad]
  double armature = 0.01;     // reflected motor inertia [kg m^2]
  double force_limit = 10.0;  // actuator torque limit [N m] (the URDF effort wins if smaller)
  void check(const std::string& group) const;
};

struct RobotModelOptions {
  int image_width = 320;           // eye camera image width [px] (the iCub's default stream)
  int image_height = 240;          // eye camera image height [px]
  double focal_length_px = 219.0;  // fy = fx at image_height [px] (real iCub 219 at 320×240)
  Eigen::Vector3d base_position{0.0, 0.0, 0.6};  // root_link (waist) in the world [m]
  double base_yaw = 3.14159265358979323846;      // about world z; pi: the robot faces +x [rad]
  JointGains torso{600.0, 40.0, 0.05, 60.0};
  JointGains head{60.0, 2.0, 0.02, 10.0};
  JointGains eyes{10.0, 0.3, 0.003, 2.0};
  JointGains arm{300.0, 3.0, 0.03, 40.0};
  JointGains hand{3.0, 0.08, 0.0005, 1.0};
  std::string left_eye_frame = "l_eye_camera";   // URDF link of the left eye's camera frame
  std::string right_eye_frame = "r_eye_camera";  // URDF link of the right eye's camera frame
  double hand_friction = 1.2;                    // sliding friction of the robot's collision geoms
  int hand_condim = 4;  // contact dimensionality of the robot's collision geoms (3,4,6)
  // Joints driven through a joint equality from another joint (follower, leader), without their
  // own actuator: the coupled ring and little fingers of the iCub hand.
  std::vector<std::pair<std::string, std::string>> coupled_joints{
      {"r_hand_little_1", "r_hand_ring_1"},
      {"r_hand_little_2", "r_hand_ring_2"},
      {"l_hand_little_1", "l_hand_ring_1"},
      {"l_hand_little_2", "l_hand_ring_2"}};

  // Vertical field of view of the eye cameras [deg]: 2 atan(H / (2 fy)).
  double fovy_degrees() const;
  void check() const;
};

// The robot's MJCF fragment (bodies under <worldbody>, actuators, equalities, mesh files).
MjcfFragment robot_fragment(const RobotDescription& description,
                            const RobotModelOptions& options = {});

// The <compiler> element the document must carry for the robot fragment (angles in radians).
std::string robot_compiler_settings();

// Attributes for the document's <option> element recommended with the robot (grasping).
inline constexpr const char* kRobotGraspOptions = "impratio=\"10\"";

// Names used in the generated model.
inline constexpr const char* kLeftEyeCamera = "left_eye";
inline constexpr const char* kRightEyeCamera = "right_eye";

}  // namespace icub::sim
