// RobotDescription — the robot's kinematic tree as read from a URDF (urdfdom), checked for the
// joints the twin drives.
//
// The twin's own iCub (models/icub/icub.urdf, written by models/icub/generate_urdf.py from the
// iKin DH tables, docs/robot.md#kinematics) uses the official iCub joint names, so any URDF with
// the same names can be swapped in (e.g. icub-models with meshes converted to STL/OBJ). Loading
// checks that every joint of `required_joint_groups()` (torso, head, eyes, both arms and hands,
// paper §2.1: 3-DoF neck, common eye tilt + independent pans, 7-DoF arms, hands) exists, moves
// (revolute) and has limits lower < upper; anything else is an icub::Error naming the file and
// the joint or field. Values only: no urdfdom types leak out, and the description never changes
// once loaded (the MJCF generator reads it, sim/model/robot_fragment.hpp).
//
//   auto description = icub::sim::load_robot_description(icub::sim::default_robot_urdf_path());
//   const JointSpec& elbow = description.joint("r_elbow");  // limits in radians
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/model/pose.hpp"

namespace icub::sim {

struct GeometrySpec {
  enum class Kind { box, cylinder, sphere, mesh };
  Kind kind = Kind::box;
  Pose origin;                                         // in the link frame
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full extents [m] (box)
  double radius = 0.0;                                 // cylinder, sphere [m]
  double length = 0.0;                                 // cylinder, along its z axis [m]
  std::string mesh_file;                               // resolved path (mesh)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};  // from the URDF material (visuals)
};

struct InertialSpec {
  double mass = 0.0;                                  // [kg]
  Pose origin;                                        // centre of mass frame in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre of mass [kg m^2]
};

struct LinkSpec {
  std::string name;
  std::optional<InertialSpec> inertial;
  std::vector<GeometrySpec> visuals;
  std::vector<GeometrySpec> collisions;
};

struct JointSpec {
  enum class Kind { revolute, continuous, prismatic, fixed };
  std::string name;
  Kind kind = Kind::fixed;
  std::string parent;                               // parent link
  std::string child;                                // child link
  Pose origin;                                      // child joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the joint frame, unit
  double lower = 0.0;                               // [rad] (or m)
  double upper = 0.0;                               // [rad] (or m)
  double effort = 0.0;                              // [N m]
  double velocity = 0.0;                            // [rad/s]
  bool moves() const { return kind != Kind::fixed; }
};

struct RobotDescription {
  std::string name;
  std::string source_file;  // the URDF it came from
  std::string root_link;
  std::vector<LinkSpec> links;
  std::vector<JointSpec> joints;
  // Joints renamed to the twin's convention while loading, (name in the file, twin name): the
  // hand joints of an icub-models URDF (`r_hand_index_1_joint` → `r_hand_index_1`).
  std::vector<std::pair<std::string, std::string>> renamed_joints;

  // Throw icub::Error naming the file and the missing name.
  const LinkSpec& link(const std::string& link_name) const;
  const JointSpec& joint(const std::string& joint_name) const;
  bool has_joint(const std::string& joint_name) const;
  // Joints whose parent is `link_name`, in file order.
  std::vector<const JointSpec*> child_joints(const std::string& link_name) const;
  // The joint whose child is `link_name` (nullptr for the root).
  const JointSpec* parent_joint(const std::string& link_name) const;
};

// The joint groups the twin needs, with the official iCub names (hands: the twin's convention,
// see models/icub/generate_urdf.py; icub-models' `<name>_joint` hand joints are accepted and
// renamed). Groups: torso, head, eyes, left_arm, right_arm, left_hand,
// right_hand.
const std::vector<std::pair<std::string, std::vector<std::string>>>& required_joint_groups();
const std::vector<std::string>& joint_group(const std::string& group_name);

// Parses and checks a URDF file. Throws icub::Error (file + joint/field) when the file is
// missing or malformed or a required joint is missing, fixed or without valid limits.
RobotDescription load_robot_description(const std::string& urdf_path);
// Same, from URDF text; `source_name` names it in errors.
RobotDescription parse_robot_description(const std::string& urdf_text,
                                         const std::string& source_name);

// models/icub/icub.urdf of the source tree, or $ICUB_TWIN_MODELS_DIR/icub/icub.urdf when set.
std::string default_robot_urdf_path();
std::string models_directory();

}  // namespace icub::sim
