#include "sim/model/demonstrator_fragment.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "model/scene_surfaces.hpp"
#include "sim/objects/object_fragment.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

// Where the hand is parked while hidden: behind the robot, below the floor.
const Eigen::Vector3d kParkedHand(-10.0, 0.0, -5.0);

// The hand frame in the world for an object at `object` shown to `viewer`: z the palm normal,
// pointing from behind the object towards the viewer; x "up" (the fingers' direction), the
// world's up made perpendicular to z; y = z × x.
Eigen::Matrix3d hand_rotation(const Eigen::Vector3d& viewer, const Eigen::Vector3d& object) {
  Eigen::Vector3d z = viewer - object;
  if (z.norm() < 1e-6) z = -Eigen::Vector3d::UnitX();
  z.normalize();
  Eigen::Vector3d x = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(z) * z;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

// Hand and forearm geoms in the hand frame: the palm's front face at z = 0 behind the object,
// four fingers and the thumb wrapping round its sides (±y) towards the viewer, the forearm
// going back (along the line of sight) and a little down from the wrist. The hand is an adult's
// (palm 8 × 7 cm) scaled down to hide behind a small object (at most to 0.6×, as fingertips
// hold small things), so that seen from the viewer the object hides most of it.
std::string hand_geoms(const std::string& prefix, const Eigen::Vector3d& object_size) {
  const double scale = std::clamp(object_size.minCoeff() / 0.085, 0.6, 1.0);
  auto at = [scale](std::initializer_list<double> values) {
    std::vector<double> scaled;
    for (double v : values) scaled.push_back(v * scale);
    std::ostringstream out;
    out.precision(9);
    for (size_t i = 0; i < scaled.size(); ++i) out << (i ? " " : "") << scaled[i];
    return out.str();
  };
  std::ostringstream g;
  const std::string common = "\" contype=\"0\" conaffinity=\"0\" group=\"1\" material=\"";
  g << "      <geom name=\"" << prefix << "_palm\" type=\"box\" size=\"" << at({0.04, 0.035, 0.01})
    << "\" pos=\"" << at({0.0, 0.0, -0.01}) << common << prefix << "_skin\"/>\n";
  const double finger_x[] = {-0.025, -0.008, 0.009, 0.026};
  for (int k = 0; k < 4; ++k) {
    g << "      <geom name=\"" << prefix << "_finger_" << k << "\" type=\"capsule\" size=\""
      << at({0.007}) << "\" fromto=\""
      << at({finger_x[k], -0.033, -0.004, finger_x[k], -0.038, 0.03}) << common << prefix
      << "_skin\"/>\n";
  }
  g << "      <geom name=\"" << prefix << "_thumb\" type=\"capsule\" size=\"" << at({0.008})
    << "\" fromto=\"" << at({-0.005, 0.033, -0.004, 0.0, 0.038, 0.03}) << common << prefix
    << "_skin\"/>\n";
  g << "      <geom name=\"" << prefix << "_forearm\" type=\"capsule\" size=\"" << at({0.026})
    << "\" fromto=\"" << at({-0.01, 0.0, -0.035, -0.06, 0.0, -0.30}) << common << prefix
    << "_sleeve\"/>\n";
  return g.str();
}

std::string rgba(const Eigen::Vector3d& c) {
  return detail::mjcf_numbers({c.x(), c.y(), c.z(), 1.0});
}

// Every geom of a fragment's bodies made contact-free (the object is carried kinematically).
std::string without_contacts(std::string worldbody) {
  const std::string from = "<geom ";
  const std::string to = "<geom contype=\"0\" conaffinity=\"0\" ";
  for (size_t at = worldbody.find(from); at != std::string::npos;
       at = worldbody.find(from, at + to.size())) {
    worldbody.replace(at, from.size(), to);
  }
  return worldbody;
}

int mocap_index(const World& world, const std::string& body) {
  const int id = world.body_id(body);
  const int mocap = world.model().body_mocapid[id];
  if (mocap < 0) throw Error("body '" + body + "' is not a mocap body").field("demonstrator");
  return mocap;
}

void write_mocap(World& world, int mocap, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  mjData& d = world.data();
  for (int i = 0; i < 3; ++i) d.mocap_pos[3 * mocap + i] = p[i];
  const Eigen::Quaterniond n = q.normalized();
  d.mocap_quat[4 * mocap + 0] = n.w();
  d.mocap_quat[4 * mocap + 1] = n.x();
  d.mocap_quat[4 * mocap + 2] = n.y();
  d.mocap_quat[4 * mocap + 3] = n.z();
}

// The hand's pose for an object centred at `pose`: the palm touches the back of the object's
// rotated bounding box (its support along the palm normal).
Pose hand_pose(const Demonstrator& demonstrator, const Pose& pose) {
  const Eigen::Matrix3d hand = hand_rotation(demonstrator.viewer, pose.position);
  const Eigen::Vector3d normal = hand.col(2);
  const Eigen::Vector3d in_object = pose.rotation.conjugate() * normal;
  const Eigen::Vector3d half = demonstrator.object_size / 2.0;
  const double support = half.cwiseProduct(in_object.cwiseAbs()).sum();
  return Pose{pose.position - support * normal, Eigen::Quaterniond(hand)};
}

}  // namespace

void DemonstratorOptions::check() const {
  auto bad = [](const std::string& message, const std::string& field) {
    return usage_error(message, "DemonstratorOptions." + field);
  };
  if (name.empty() || name.find_first_of("\"<>&' ") != std::string::npos)
    throw bad("must be a non-empty XML-safe name", "name");
  if (object_scene_name.empty()) throw bad("must not be empty", "object_scene_name");
  if (skin_colour.minCoeff() < 0 || skin_colour.maxCoeff() > 1)
    throw bad("colour channels must lie in [0, 1]", "skin_colour");
  if (sleeve_colour.minCoeff() < 0 || sleeve_colour.maxCoeff() > 1)
    throw bad("colour channels must lie in [0, 1]", "sleeve_colour");
}

Demonstrator add_demonstrator(BuiltScene& scene, const ObjectSpec& object,
                              const DemonstratorOptions& options) {
  options.check();
  Demonstrator demo;
  demo.hand_mocap_body = options.name + "_hand";
  demo.object_mocap_body = options.name + "_object";
  demo.object_body = "obj_" + options.object_scene_name;
  demo.object_scene_name = options.object_scene_name;
  demo.object_size = object.size;
  for (const PlacedObject& placed : scene.objects) {
    if (placed.name == demo.object_scene_name || placed.body_name == demo.object_body) {
      throw usage_error("the scene already has an object named '" + placed.name + "'",
                        "DemonstratorOptions.object_scene_name");
    }
  }

  // The held object, its bounding-box centre at the mocap origin.
  ObjectPlacement placement;
  placement.body_name = demo.object_body;
  placement.position = {0.0, 0.0, -object.size.z() / 2.0};
  placement.free_joint = false;
  placement.variation_seed = options.object_variation_seed;
  ObjectFragmentOptions object_options;
  object_options.segments = options.object_mesh_segments;
  MjcfFragment held = object_fragment(object, placement, object_options);

  MjcfFragment f;
  f.assets = held.assets + "  <material name=\"" + options.name + "_skin\" rgba=\"" +
             rgba(options.skin_colour) + "\" specular=\"0.1\"/>\n  <material name=\"" +
             options.name + "_sleeve\" rgba=\"" + rgba(options.sleeve_colour) +
             "\" specular=\"0.05\"/>\n";
  f.files = held.files;
  std::ostringstream body;
  body << "  <body name=\"" << demo.object_mocap_body << "\" mocap=\"true\" pos=\""
       << detail::mjcf_numbers({0.4, 0.0, 1.0}) << "\">\n"
       << without_contacts(held.worldbody) << "  </body>\n";
  body << "  <body name=\"" << demo.hand_mocap_body << "\" mocap=\"true\" pos=\""
       << detail::mjcf_numbers({kParkedHand.x(), kParkedHand.y(), kParkedHand.z()}) << "\">\n"
       << hand_geoms(options.name, object.size) << "  </body>\n";
  f.worldbody = body.str();
  scene.fragment.append(f);

  // Segmentation: the hand is the demonstrator; the held object keeps its catalogue id, which
  // no other body may carry.
  for (PlacedObject& placed : scene.objects) {
    if (placed.segmentation_id != object.id) continue;
    placed.segmentation_id = segmentation_id::room;
    for (SegmentationLabel& label : scene.labels)
      if (label.root_body == placed.body_name) label.id = segmentation_id::room;
  }
  scene.labels.push_back({demo.hand_mocap_body, segmentation_id::demonstrator});
  scene.labels.push_back({demo.object_body, object.id});
  scene.objects.push_back(
      {demo.object_scene_name, object.name, demo.object_body, object.id, /*free=*/false});
  return demo;
}

void set_demonstrator_pose(World& world, const Demonstrator& demonstrator,
                           const Pose& object_centre) {
  write_mocap(world, mocap_index(world, demonstrator.object_mocap_body), object_centre.position,
              object_centre.rotation);
  const Pose hand = hand_pose(demonstrator, object_centre);
  write_mocap(world, mocap_index(world, demonstrator.hand_mocap_body), hand.position,
              hand.rotation);
}

void hide_demonstrator_hand(World& world, const Demonstrator& demonstrator, bool hidden) {
  const int hand = mocap_index(world, demonstrator.hand_mocap_body);
  if (hidden) {
    write_mocap(world, hand, kParkedHand, Eigen::Quaterniond::Identity());
    return;
  }
  const int object = mocap_index(world, demonstrator.object_mocap_body);
  const mjData& d = world.data();
  Pose pose;
  pose.position = Eigen::Vector3d(d.mocap_pos + 3 * object);
  pose.rotation = Eigen::Quaterniond(d.mocap_quat[4 * object], d.mocap_quat[4 * object + 1],
                                     d.mocap_quat[4 * object + 2], d.mocap_quat[4 * object + 3]);
  const Pose palm = hand_pose(demonstrator, pose);
  write_mocap(world, hand, palm.position, palm.rotation);
}

}  // namespace icub::sim
