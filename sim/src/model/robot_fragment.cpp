#include "sim/model/robot_fragment.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "common/error.hpp"

namespace icub::sim {
namespace {

std::string num(double v) {
  std::ostringstream out;
  out << std::setprecision(10) << (std::abs(v) < 1e-14 ? 0.0 : v);
  return out.str();
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string quat(const Eigen::Quaterniond& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string pose_attributes(const Pose& p) {
  return "pos=\"" + vec(p.position) + "\" quat=\"" + quat(p.rotation) + "\"";
}

bool is_empty_frame(const RobotDescription& d, const LinkSpec& link) {
  return !link.inertial && link.visuals.empty() && link.collisions.empty() &&
         d.child_joints(link.name).empty();
}

const JointGains& gains_for(const std::string& joint, const RobotModelOptions& o) {
  for (const auto& [group, joints] : required_joint_groups()) {
    for (const auto& name : joints) {
      if (name != joint) continue;
      if (group == "torso") return o.torso;
      if (group == "head") return o.head;
      if (group == "eyes") return o.eyes;
      if (group == "left_hand" || group == "right_hand") return o.hand;
      return o.arm;
    }
  }
  return joint.find("_hand_") != std::string::npos ? o.hand : o.arm;
}

class Writer {
 public:
  Writer(const RobotDescription& d, const RobotModelOptions& o) : d_(d), o_(o) {
    for (const auto& [follower, leader] : o.coupled_joints)
      if (d.has_joint(follower) && d.has_joint(leader)) followers_[follower] = leader;
  }

  MjcfFragment write() {
    Pose base;
    base.position = o_.base_position;
    base.rotation = Eigen::AngleAxisd(o_.base_yaw, Eigen::Vector3d::UnitZ());
    body(d_.link(d_.root_link), base, nullptr, 1);
    for (const auto& [follower, leader] : followers_)
      fragment_.equalities += "  <joint name=\"couple_" + follower + "\" joint1=\"" + follower +
                              "\" joint2=\"" + leader + "\" polycoef=\"0 1 0 0 0\"/>\n";
    if (cameras_ != 2)
      throw Error(
          "eye camera frames not found (RobotModelOptions.left_eye_frame / "
          "right_eye_frame name URDF links)")
          .file(d_.source_file)
          .field("link " + o_.left_eye_frame + ", " + o_.right_eye_frame);
    return fragment_;
  }

 private:
  void body(const LinkSpec& link, const Pose& pose, const JointSpec* joint, int depth) {
    const std::string pad(static_cast<size_t>(depth) * 2, ' ');
    auto& xml = fragment_.worldbody;
    xml += pad + "<body name=\"" + link.name + "\" " + pose_attributes(pose) + ">\n";
    if (joint && joint->moves()) joint_element(*joint, pad + "  ");
    if (link.inertial) {
      const auto& in = *link.inertial;
      // MJCF's fullinertia takes no orientation: express the tensor in the link frame.
      const Eigen::Matrix3d r = in.origin.rotation.toRotationMatrix();
      const Eigen::Matrix3d i = r * in.inertia * r.transpose();
      xml += pad + "  <inertial pos=\"" + vec(in.origin.position) + "\" mass=\"" + num(in.mass) +
             "\" fullinertia=\"" + num(i(0, 0)) + " " + num(i(1, 1)) + " " + num(i(2, 2)) + " " +
             num(i(0, 1)) + " " + num(i(0, 2)) + " " + num(i(1, 2)) + "\"/>\n";
    }
    for (size_t k = 0; k < link.visuals.size(); ++k)
      geom(link.visuals[k], link.name + "_visual_" + std::to_string(k), false, pad + "  ");
    for (size_t k = 0; k < link.collisions.size(); ++k)
      geom(link.collisions[k], link.name + "_collision_" + std::to_string(k), true, pad + "  ");
    camera_if_eye(link.name, Pose{}, pad + "  ");
    for (const JointSpec* child : d_.child_joints(link.name)) {
      const LinkSpec& child_link = d_.link(child->child);
      if (!child->moves() && is_empty_frame(d_, child_link)) {
        xml += pad + "  <site name=\"" + child_link.name + "\" " + pose_attributes(child->origin) +
               " size=\"0.004\" group=\"4\" rgba=\"1 0.2 0.2 1\"/>\n";
        camera_if_eye(child_link.name, child->origin, pad + "  ");
      } else {
        body(child_link, child->origin, child, depth + 1);
      }
    }
    xml += pad + "</body>\n";
  }

  void joint_element(const JointSpec& j, const std::string& pad) {
    const JointGains& g = gains_for(j.name, o_);
    const char* type = j.kind == JointSpec::Kind::prismatic ? "slide" : "hinge";
    const bool limited = j.kind != JointSpec::Kind::continuous;
    auto& xml = fragment_.worldbody;
    xml += pad + "<joint name=\"" + j.name + "\" type=\"" + type + "\" axis=\"" + vec(j.axis) +
           "\" damping=\"" + num(g.damping) + "\" armature=\"" + num(g.armature) + "\"";
    if (limited) xml += " limited=\"true\" range=\"" + num(j.lower) + " " + num(j.upper) + "\"";
    xml += "/>\n";
    if (followers_.count(j.name)) return;  // driven by its leader through an equality
    const double force = j.effort > 0.0 ? std::min(j.effort, g.force_limit) : g.force_limit;
    fragment_.actuators += "  <position name=\"" + j.name + "\" joint=\"" + j.name + "\" kp=\"" +
                           num(g.kp) + "\" forcelimited=\"true\" forcerange=\"" + num(-force) +
                           " " + num(force) + "\"";
    if (limited)
      fragment_.actuators +=
          " ctrllimited=\"true\" ctrlrange=\"" + num(j.lower) + " " + num(j.upper) + "\"";
    fragment_.actuators += "/>\n";
  }

  void geom(const GeometrySpec& g, const std::string& name, bool collision,
            const std::string& pad) {
    std::string shape;
    switch (g.kind) {
      case GeometrySpec::Kind::box:
        shape = "type=\"box\" size=\"" + vec(g.box_size / 2.0) + "\"";
        break;
      case GeometrySpec::Kind::cylinder:
        shape = "type=\"cylinder\" size=\"" + num(g.radius) + " " + num(g.length / 2.0) + "\"";
        break;
      case GeometrySpec::Kind::sphere:
        shape = "type=\"sphere\" size=\"" + num(g.radius) + "\"";
        break;
      case GeometrySpec::Kind::mesh:
        shape = "type=\"mesh\" mesh=\"" + mesh_asset(g) + "\"";
        break;
    }
    auto& xml = fragment_.worldbody;
    xml += pad + "<geom name=\"" + name + "\" " + shape + " " + pose_attributes(g.origin);
    if (collision) {
      xml += " group=\"3\" contype=\"2\" conaffinity=\"1\" condim=\"" +
             std::to_string(o_.hand_condim) + "\" friction=\"" + num(o_.hand_friction) +
             " 0.01 0.0002\" rgba=\"0.9 0.4 0.4 0.5\"/>\n";
    } else {
      xml += " group=\"1\" contype=\"0\" conaffinity=\"0\" rgba=\"" + num(g.rgba[0]) + " " +
             num(g.rgba[1]) + " " + num(g.rgba[2]) + " " + num(g.rgba[3]) + "\"/>\n";
    }
  }

  std::string mesh_asset(const GeometrySpec& g) {
    auto found = meshes_.find(g.mesh_file);
    if (found != meshes_.end()) return found->second;
    std::ifstream in(g.mesh_file, std::ios::binary);
    if (!in) throw Error("cannot read mesh").file(g.mesh_file).field("robot mesh");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const std::string name = "robot_mesh_" + std::to_string(meshes_.size());
    std::string extension = std::filesystem::path(g.mesh_file).extension().string();
    for (auto& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::string file = name + extension;
    fragment_.files.emplace_back(file, bytes.str());
    fragment_.assets += "  <mesh name=\"" + name + "\" file=\"" + file + "\" scale=\"" +
                        vec(g.mesh_scale) + "\"/>\n";
    meshes_[g.mesh_file] = name;
    return name;
  }

  void camera_if_eye(const std::string& link, const Pose& frame, const std::string& pad) {
    const char* camera = link == o_.left_eye_frame    ? kLeftEyeCamera
                         : link == o_.right_eye_frame ? kRightEyeCamera
                                                      : nullptr;
    if (!camera) return;
    // Eye frame: z forward, y down; MuJoCo camera: -z forward, y up: turn by pi about x.
    Pose pose = frame;
    pose.rotation = frame.rotation * Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
    fragment_.worldbody += pad + "<camera name=\"" + camera + "\" " + pose_attributes(pose) +
                           " fovy=\"" + num(o_.fovy_degrees()) + "\"/>\n";
    ++cameras_;
  }

  const RobotDescription& d_;
  const RobotModelOptions& o_;
  std::map<std::string, std::string> followers_;
  std::map<std::string, std::string> meshes_;
  MjcfFragment fragment_;
  int cameras_ = 0;
};

}  // namespace

void JointGains::check(const std::string& group) const {
  const std::string f = "RobotModelOptions." + group;
  if (!(kp > 0.0)) throw usage_error("kp must be positive", f + ".kp");
  if (!(damping >= 0.0)) throw usage_error("damping must be >= 0", f + ".damping");
  if (!(armature >= 0.0)) throw usage_error("armature must be >= 0", f + ".armature");
  if (!(force_limit > 0.0)) throw usage_error("force_limit must be positive", f + ".force_limit");
}

double RobotModelOptions::fovy_degrees() const {
  return 2.0 * std::atan(image_height / (2.0 * focal_length_px)) * 180.0 / M_PI;
}

void RobotModelOptions::check() const {
  if (image_width <= 0 || image_width > 8192)
    throw usage_error("image width must be in 1..8192", "RobotModelOptions.image_width");
  if (image_height <= 0 || image_height > 8192)
    throw usage_error("image height must be in 1..8192", "RobotModelOptions.image_height");
  if (!(focal_length_px > 0.0) || !std::isfinite(focal_length_px))
    throw usage_error("focal length must be positive", "RobotModelOptions.focal_length_px");
  if (!base_position.allFinite())
    throw usage_error("base position must be finite", "RobotModelOptions.base_position");
  if (!std::isfinite(base_yaw))
    throw usage_error("base yaw must be finite", "RobotModelOptions.base_yaw");
  torso.check("torso");
  head.check("head");
  eyes.check("eyes");
  arm.check("arm");
  hand.check("hand");
  if (!(hand_friction > 0.0))
    throw usage_error("friction must be positive", "RobotModelOptions.hand_friction");
  if (hand_condim != 1 && hand_condim != 3 && hand_condim != 4 && hand_condim != 6)
    throw usage_error("condim must be 1, 3, 4 or 6", "RobotModelOptions.hand_condim");
  if (left_eye_frame.empty() || right_eye_frame.empty() || left_eye_frame == right_eye_frame)
    throw usage_error("eye frames must be two different link names",
                      "RobotModelOptions.left_eye_frame");
}

MjcfFragment robot_fragment(const RobotDescription& description, const RobotModelOptions& options) {
  options.check();
  return Writer(description, options).write();
}

std::string robot_compiler_settings() {
  return "<compiler angle=\"radian\" inertiafromgeom=\"auto\"/>";
}

}  // namespace icub::sim
