#include "sim/model/demonstrator_fragment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "model/demonstrator_state.hpp"
#include "model/scene_surfaces.hpp"
#include "sim/objects/object_fragment.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

using detail::DemonstratorState;
using detail::FingerChain;

// How far behind the object's first pose the person stands when Demonstrator::stand_at is unset.
constexpr double kStandBehindM = 0.4;
// The right shoulder's distance from a person's midline, about (person_build).
constexpr double kRightShoulderOffsetM = 0.2;
// How far behind the middle of the demonstration the person stands: the torso then keeps more
// than the depth cue's two 0.12 m bands (perception/disparity_blobber.hpp) behind the object.
constexpr double kStandBehindMiddleM = 0.45;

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

std::string numbers(const Eigen::Vector3d& v) {
  return detail::mjcf_numbers({v.x(), v.y(), v.z()});
}

// The hand frame's fingers (see hand_geoms): knuckles on the palm's edge at the person's left,
// index to little finger bottom to top, the thumb from the wrist's side, low.
std::array<FingerChain, 5> hand_fingers(double s) {
  std::array<FingerChain, 5> fingers;
  const double height[4] = {-0.0285, -0.0095, 0.0095, 0.0285};
  const std::array<double, 3> lengths[5] = {{0.043, 0.025, 0.021},
                                            {0.047, 0.029, 0.022},
                                            {0.044, 0.027, 0.021},
                                            {0.035, 0.020, 0.018},
                                            {0.040, 0.032, 0.026}};
  const double thickness[5] = {1.0, 1.0, 0.96, 0.88, 1.2};
  for (size_t f = 0; f < 5; ++f) {
    FingerChain& c = fingers[f];
    for (size_t j = 0; j < 3; ++j) {
      c.length[j] = s * lengths[f][j];
      c.radius[j] = s * thickness[f] * (0.0088 - 0.0005 * double(j));
    }
    c.closing = Eigen::Vector3d::UnitZ();
    if (f < 4) {
      c.knuckle =
          s * Eigen::Vector3d(height[f], -0.0475, 0.0) - c.radius[0] * Eigen::Vector3d::UnitZ();
      c.open = -Eigen::Vector3d::UnitY();
    } else {
      c.knuckle = s * Eigen::Vector3d(-0.03, 0.0475, 0.0) - c.radius[0] * Eigen::Vector3d::UnitZ();
      c.open = Eigen::Vector3d::UnitY();
    }
  }
  return fingers;
}

// The palm in the hand frame: z the palm normal towards the viewer (front face at z = 0), x up,
// y towards the wrist (the person's right).
std::string hand_geoms(const std::string& prefix, double s) {
  std::ostringstream g;
  const std::string common = "\" contype=\"0\" conaffinity=\"0\" group=\"1\" material=\"" + prefix;
  g << "    <geom type=\"box\" size=\"" << numbers(s * Eigen::Vector3d(0.04, 0.0475, 0.0125))
    << "\" pos=\"" << numbers(s * Eigen::Vector3d(0, 0, -0.0125)) << common << "_skin\"/>\n";
  return g.str();
}

std::string phalanx_geoms(const std::string& prefix, double length, double radius) {
  std::ostringstream g;
  g << "    <geom type=\"capsule\" size=\"" << radius << "\" fromto=\"0 0 0 0 0 " << -length
    << "\" contype=\"0\" conaffinity=\"0\" group=\"1\" material=\"" << prefix << "_skin\"/>\n";
  return g.str();
}

// A lab stool (origin on the floor, the seat's top at `seat_top`): a round seat on a post and a
// five-legged base.
std::string stool_geoms(const std::string& prefix, double seat_top) {
  std::ostringstream g;
  const std::string common =
      "\" contype=\"0\" conaffinity=\"0\" group=\"1\" material=\"" + prefix + "_stool\"/>\n";
  g << "    <geom type=\"cylinder\" size=\"0.18 0.03\" pos=\"0 0 " << seat_top - 0.03 << common;
  g << "    <geom type=\"capsule\" size=\"0.025\" fromto=\"0 0 0.06 0 0 " << seat_top - 0.06
    << common;
  for (int leg = 0; leg < 5; ++leg) {
    const double a = 2.0 * std::numbers::pi * leg / 5.0;
    g << "    <geom type=\"capsule\" size=\"0.014\" fromto=\"0 0 0.06 "
      << numbers(Eigen::Vector3d(0.28 * std::cos(a), 0.28 * std::sin(a), 0.03)) << common;
  }
  return g.str();
}

std::string mocap_body(const std::string& name, const std::string& geoms) {
  return "  <body name=\"" + name + "\" mocap=\"true\" pos=\"0 0 -20\">\n" + geoms + "  </body>\n";
}

}  // namespace

void DemonstratorOptions::check() const {
  auto bad = [](const std::string& message, const std::string& field) {
    return usage_error(message, "DemonstratorOptions." + field);
  };
  if (name.empty() || name.find_first_of("\"<>&' ") != std::string::npos)
    throw bad("must be a non-empty XML-safe name", "name");
  if (object_scene_name.empty()) throw bad("must not be empty", "object_scene_name");
  if (look) {
    if (!(look->height >= 1.2 && look->height <= 2.2))
      throw bad("must lie within 1.2..2.2 m", "look.height");
    if (!(look->shoulder_width >= 0.25 && look->shoulder_width <= 0.6))
      throw bad("must lie within 0.25..0.6 m", "look.shoulder_width");
    look->shirt.check();
  }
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
  demo.look = options.look ? *options.look : person_look(options.look_seed);
  demo.bodies = person_bodies(options.name);
  for (const PlacedObject& placed : scene.objects) {
    if (placed.name == demo.object_scene_name || placed.body_name == demo.object_body) {
      throw usage_error("the scene already has an object named '" + placed.name + "'",
                        "DemonstratorOptions.object_scene_name");
    }
  }
  auto state = std::make_shared<DemonstratorState>();
  state->build = person_build(demo.look);
  // An adult's hand, a little smaller behind a small object (people hold small things in their
  // fingertips), so that seen from the viewer the object hides most of the palm.
  state->hand_scale = state->build.scale * std::clamp(object.size.minCoeff() / 0.085, 0.6, 1.0);
  state->fingers = hand_fingers(state->hand_scale);
  for (size_t f = 0; f < 5; ++f)
    for (size_t j = 0; j < 3; ++j)
      state->phalanx_bodies[f][j] =
          options.name + "_finger_" + std::to_string(f) + "_" + std::to_string(j);
  if (options.seated) state->stool_body = options.name + "_stool";
  demo.state = state;

  // The held object, its bounding-box centre at the mocap origin.
  ObjectPlacement placement;
  placement.body_name = demo.object_body;
  placement.position = {0.0, 0.0, -object.size.z() / 2.0};
  placement.free_joint = false;
  placement.variation_seed = options.object_variation_seed;
  ObjectFragmentOptions object_options;
  object_options.segments = options.object_mesh_segments;
  MjcfFragment held = object_fragment(object, placement, object_options);

  MjcfFragment f = person_fragment(options.name, demo.look, /*right_hand=*/false);
  f.assets += held.assets;
  f.files.insert(f.files.end(), held.files.begin(), held.files.end());
  std::string body = "  <body name=\"" + demo.object_mocap_body +
                     "\" mocap=\"true\" pos=\"0.4 0 1\">\n" + without_contacts(held.worldbody) +
                     "  </body>\n";
  body += mocap_body(demo.hand_mocap_body, hand_geoms(options.name, state->hand_scale));
  for (size_t fi = 0; fi < 5; ++fi)
    for (size_t j = 0; j < 3; ++j)
      body += mocap_body(
          state->phalanx_bodies[fi][j],
          phalanx_geoms(options.name, state->fingers[fi].length[j], state->fingers[fi].radius[j]));
  if (options.seated) {
    // The seat under the pelvis and the thighs (their capsules reach 0.062 of the scale below the
    // hip joints).
    const double seat_top = seated_hip_height(state->build) - 0.07 * state->build.scale;
    f.assets += "  <material name=\"" + options.name +
                "_stool\" rgba=\"0.16 0.16 0.18 1\" specular=\"0.3\"/>\n";
    body += mocap_body(state->stool_body, stool_geoms(options.name, seat_top));
  }
  f.worldbody += body;
  scene.fragment.append(f);

  // Segmentation: the person is the demonstrator; the held object keeps its catalogue id, which
  // no other body may carry.
  for (PlacedObject& placed : scene.objects) {
    if (placed.segmentation_id != object.id) continue;
    placed.segmentation_id = segmentation_id::room;
    for (SegmentationLabel& label : scene.labels)
      if (label.root_body == placed.body_name) label.id = segmentation_id::room;
  }
  for (const std::string& b : detail::demonstrator_body_names(demo))
    scene.labels.push_back({b, segmentation_id::demonstrator});
  if (options.seated) scene.labels.push_back({state->stool_body, segmentation_id::room});
  scene.labels.push_back({demo.object_body, object.id});
  scene.objects.push_back(
      {demo.object_scene_name, object.name, demo.object_body, object.id, /*free=*/false});
  return demo;
}

void set_demonstrator_pose(World& world, const Demonstrator& demonstrator,
                           const Pose& object_centre) {
  if (!demonstrator.state) throw usage_error("not made by add_demonstrator", "demonstrator");
  DemonstratorState& s = *demonstrator.state;
  detail::write_mocap(world, demonstrator.object_mocap_body, object_centre);
  if (!s.stand) {
    Eigen::Vector3d behind = object_centre.position - demonstrator.viewer;
    behind.z() = 0.0;
    if (behind.norm() < 1e-6) behind = Eigen::Vector3d::UnitX();
    s.stand = demonstrator.stand_at
                  ? *demonstrator.stand_at
                  : Eigen::Vector3d(object_centre.position + kStandBehindM * behind.normalized());
    s.stand->z() = 0.0;
  }
  detail::pose_demonstrator(world, demonstrator, object_centre);
  detail::write_demonstrator(world, demonstrator, false);
}

void hide_demonstrator_hand(World& world, const Demonstrator& demonstrator, bool hidden) {
  if (!demonstrator.state) throw usage_error("not made by add_demonstrator", "demonstrator");
  detail::write_demonstrator(world, demonstrator, hidden);
}

Eigen::Vector3d demonstrator_stand_point(const SceneSpec& spec, const Eigen::Vector3d& viewer,
                                         const Eigen::Vector3d& middle) {
  Eigen::Vector3d away = middle - viewer;
  away.z() = 0.0;
  away = away.norm() > 1e-6 ? away.normalized() : Eigen::Vector3d::UnitX();
  double behind = kStandBehindMiddleM;
  if (spec.table.enabled && away.x() > 0.1) {
    const double far_edge = spec.table.position.x() + spec.table.size.x() / 2.0 + 0.12;
    behind = std::max(behind, (far_edge - middle.x()) / away.x());
  }
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(-away);
  Eigen::Vector3d stand = middle + behind * away + kRightShoulderOffsetM * left;
  stand.z() = 0.0;
  return stand;
}

DemonstratorHand demonstrator_hand(const Demonstrator& demonstrator) {
  if (!demonstrator.state) throw usage_error("not made by add_demonstrator", "demonstrator");
  return demonstrator.state->hand;
}

}  // namespace icub::sim
