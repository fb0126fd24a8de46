#include "sim/model/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "common/error.hpp"

namespace icub::sim {
namespace {

Pose to_pose(const urdf::Pose& p) {
  Pose pose;
  pose.position = {p.position.x, p.position.y, p.position.z};
  pose.rotation = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  pose.rotation.normalize();
  return pose;
}

// Resolves "package://pkg/rest" and relative mesh paths against the URDF's folder and its
// parents (so a converted icub-models tree works in place).
std::string resolve_mesh(const std::string& filename, const std::string& urdf_dir) {
  namespace fs = std::filesystem;
  std::string relative = filename;
  const std::string package = "package://";
  const std::string file_scheme = "file://";
  if (relative.rfind(file_scheme, 0) == 0) return relative.substr(file_scheme.size());
  if (relative.rfind(package, 0) == 0) {
    relative = relative.substr(package.size());
    const auto slash = relative.find('/');
    if (slash != std::string::npos) relative = relative.substr(slash + 1);
  }
  if (fs::path(relative).is_absolute()) return relative;
  // The non-throwing overload: a name too long for the file system is simply not found there.
  std::error_code error;
  for (fs::path dir = urdf_dir.empty() ? fs::path(".") : fs::path(urdf_dir); !dir.empty();
       dir = dir.parent_path()) {
    if (fs::exists(dir / relative, error)) return (dir / relative).string();
    if (dir == dir.parent_path()) break;
  }
  return (fs::path(urdf_dir) / relative).string();
}

GeometrySpec to_geometry(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
                         const std::string& urdf_dir, const std::string& where,
                         const std::string& source) {
  if (!geometry) throw Error("geometry missing").file(source).field(where);
  GeometrySpec spec;
  spec.origin = to_pose(origin);
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      spec.kind = GeometrySpec::Kind::box;
      spec.box_size = {box.dim.x, box.dim.y, box.dim.z};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      spec.kind = GeometrySpec::Kind::cylinder;
      spec.radius = cylinder.radius;
      spec.length = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      spec.kind = GeometrySpec::Kind::sphere;
      spec.radius = static_cast<const urdf::Sphere&>(*geometry).radius;
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
      spec.kind = GeometrySpec::Kind::mesh;
      spec.mesh_file = resolve_mesh(mesh.filename, urdf_dir);
      spec.mesh_scale = {mesh.scale.x, mesh.scale.y, mesh.scale.z};
      break;
    }
  }
  return spec;
}

JointSpec::Kind to_kind(int type, const std::string& joint, const std::string& source) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return JointSpec::Kind::revolute;
    case urdf::Joint::CONTINUOUS:
      return JointSpec::Kind::continuous;
    case urdf::Joint::PRISMATIC:
      return JointSpec::Kind::prismatic;
    case urdf::Joint::FIXED:
      return JointSpec::Kind::fixed;
    default:
      throw Error("joint type not supported by the twin (revolute, continuous, prismatic, fixed)")
          .file(source)
          .field("joint " + joint);
  }
}

// icub-models' hands name their joints `<side>_hand_<finger>_<n>_joint` (thumb 0–3, index 0–3
// with index_0 the adduction, ...), the twin's `<side>_hand_<finger>_<n>` for the same
// phalanges: a required hand joint that is missing under the twin's name but present with the
// `_joint` suffix is renamed, and the renaming recorded. Other joints keep their names.
void adopt_official_hand_names(RobotDescription& description) {
  for (const auto& [group, names] : required_joint_groups()) {
    if (group != "left_hand" && group != "right_hand") continue;
    for (const std::string& name : names) {
      if (description.has_joint(name)) continue;
      const std::string official = name + "_joint";
      for (JointSpec& joint : description.joints) {
        if (joint.name != official) continue;
        joint.name = name;
        description.renamed_joints.emplace_back(official, name);
      }
    }
  }
}

void check_required_joints(const RobotDescription& description) {
  for (const auto& [group, names] : required_joint_groups()) {
    for (const std::string& name : names) {
      const std::string field = "joint " + name;
      if (!description.has_joint(name))
        throw Error("required joint missing (group " + group + ")")
            .file(description.source_file)
            .field(field);
      const JointSpec& joint = description.joint(name);
      if (joint.kind != JointSpec::Kind::revolute)
        throw Error("required joint must be revolute with limits (group " + group + ")")
            .file(description.source_file)
            .field(field);
      if (!(joint.lower < joint.upper))
        throw Error("joint limits must satisfy lower < upper")
            .file(description.source_file)
            .field(field + ".limit");
    }
  }
}

RobotDescription convert(const urdf::ModelInterface& model, const std::string& source) {
  const std::string urdf_dir = std::filesystem::path(source).parent_path().string();
  RobotDescription description;
  description.name = model.getName();
  description.source_file = source;
  if (!model.getRoot()) throw Error("URDF has no root link").file(source).field("robot");
  description.root_link = model.getRoot()->name;
  for (const auto& [name, link] : model.links_) {
    LinkSpec spec;
    spec.name = name;
    if (link->inertial) {
      InertialSpec inertial;
      inertial.mass = link->inertial->mass;
      inertial.origin = to_pose(link->inertial->origin);
      const auto& i = *link->inertial;
      inertial.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
      if (!(inertial.mass > 0.0))
        throw Error("inertial mass must be positive").file(source).field("link " + name);
      spec.inertial = inertial;
    }
    for (const auto& visual : link->visual_array) {
      GeometrySpec geometry = to_geometry(visual->geometry, visual->origin, urdf_dir,
                                          "link " + name + ".visual", source);
      if (visual->material)
        geometry.rgba = {visual->material->color.r, visual->material->color.g,
                         visual->material->color.b, visual->material->color.a};
      spec.visuals.push_back(geometry);
    }
    for (const auto& collision : link->collision_array)
      spec.collisions.push_back(to_geometry(collision->geometry, collision->origin, urdf_dir,
                                            "link " + name + ".collision", source));
    description.links.push_back(std::move(spec));
  }
  for (const auto& [name, joint] : model.joints_) {
    JointSpec spec;
    spec.name = name;
    spec.kind = to_kind(joint->type, name, source);
    spec.parent = joint->parent_link_name;
    spec.child = joint->child_link_name;
    spec.origin = to_pose(joint->parent_to_joint_origin_transform);
    spec.axis = {joint->axis.x, joint->axis.y, joint->axis.z};
    if (spec.moves()) {
      if (!(spec.axis.norm() > 1e-9))
        throw Error("joint axis must be non-zero").file(source).field("joint " + name + ".axis");
      spec.axis.normalize();
    }
    if (joint->limits) {
      spec.lower = joint->limits->lower;
      spec.upper = joint->limits->upper;
      spec.effort = joint->limits->effort;
      spec.velocity = joint->limits->velocity;
    }
    description.joints.push_back(std::move(spec));
  }
  adopt_official_hand_names(description);
  check_required_joints(description);
  return description;
}

std::vector<std::string> side_names(const char* side, const std::vector<std::string>& stems) {
  std::vector<std::string> names;
  for (const auto& stem : stems) names.push_back(std::string(side) + stem);
  return names;
}

}  // namespace

const LinkSpec& RobotDescription::link(const std::string& link_name) const {
  for (const auto& l : links)
    if (l.name == link_name) return l;
  throw Error("link not found").file(source_file).field("link " + link_name);
}

const JointSpec& RobotDescription::joint(const std::string& joint_name) const {
  for (const auto& j : joints)
    if (j.name == joint_name) return j;
  throw Error("joint not found").file(source_file).field("joint " + joint_name);
}

bool RobotDescription::has_joint(const std::string& joint_name) const {
  return std::any_of(joints.begin(), joints.end(),
                     [&](const JointSpec& j) { return j.name == joint_name; });
}

std::vector<const JointSpec*> RobotDescription::child_joints(const std::string& link_name) const {
  std::vector<const JointSpec*> children;
  for (const auto& j : joints)
    if (j.parent == link_name) children.push_back(&j);
  return children;
}

const JointSpec* RobotDescription::parent_joint(const std::string& link_name) const {
  for (const auto& j : joints)
    if (j.child == link_name) return &j;
  return nullptr;
}

const std::vector<std::pair<std::string, std::vector<std::string>>>& required_joint_groups() {
  static const std::vector<std::string> arm = {"_shoulder_pitch", "_shoulder_roll", "_shoulder_yaw",
                                               "_elbow",          "_wrist_prosup",  "_wrist_pitch",
                                               "_wrist_yaw"};
  static const std::vector<std::string> hand = {"_hand_thumb_0",  "_hand_thumb_1", "_hand_thumb_2",
                                                "_hand_index_1",  "_hand_index_2", "_hand_middle_1",
                                                "_hand_middle_2", "_hand_ring_1",  "_hand_ring_2",
                                                "_hand_little_1", "_hand_little_2"};
  static const std::vector<std::pair<std::string, std::vector<std::string>>> groups = {
      {"torso", {"torso_pitch", "torso_roll", "torso_yaw"}},
      {"head", {"neck_pitch", "neck_roll", "neck_yaw"}},
      {"eyes", {"eyes_tilt", "l_eye_pan", "r_eye_pan"}},
      {"left_arm", side_names("l", arm)},
      {"right_arm", side_names("r", arm)},
      {"left_hand", side_names("l", hand)},
      {"right_hand", side_names("r", hand)},
  };
  return groups;
}

const std::vector<std::string>& joint_group(const std::string& group_name) {
  for (const auto& [name, joints] : required_joint_groups())
    if (name == group_name) return joints;
  throw usage_error("unknown joint group '" + group_name +
                        "' (torso, head, eyes, left_arm, right_arm, left_hand, right_hand)",
                    "joint group");
}

RobotDescription parse_robot_description(const std::string& urdf_text,
                                         const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr model;
  // urdfdom reports through console_bridge (stderr); the library reports through icub::Error.
  const auto level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  try {
    model = urdf::parseURDF(urdf_text);
  } catch (const std::exception& e) {
    console_bridge::setLogLevel(level);
    throw Error(std::string("malformed URDF: ") + e.what()).file(source_name);
  }
  console_bridge::setLogLevel(level);
  if (!model)
    throw Error(
        "malformed URDF (urdfdom could not parse it: XML syntax, a link or joint "
        "without a name, a joint naming an unknown link, or no single root)")
        .file(source_name);
  return convert(*model, source_name);
}

RobotDescription load_robot_description(const std::string& urdf_path) {
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) throw Error("cannot open the robot description").file(urdf_path);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_robot_description(text.str(), urdf_path);
}

std::string models_directory() {
  if (const char* env = std::getenv("ICUB_TWIN_MODELS_DIR"); env && *env) return env;
  return ICUB_TWIN_MODELS_DIR;
}

std::string default_robot_urdf_path() {
  return (std::filesystem::path(models_directory()) / "icub" / "icub.urdf").string();
}

}  // namespace icub::sim
