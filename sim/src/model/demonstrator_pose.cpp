// Posing the demonstrator (model/demonstrator_state.hpp): the palm behind the held object, the
// fingers closed round it, the torso leaning towards it and the right arm reaching the palm.
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "model/demonstrator_state.hpp"
#include "sim/model/arm_ik.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim::detail {
namespace {

const Pose kParked = parked();
// The grip is recomputed when the object turns or shifts in the hand by more than this.
constexpr double kGripAngleRad = 0.05, kGripShiftM = 0.0025;
// The torso leans forward from the hips (rad) to keep the wrist between these shares of the
// arm's reach from the shoulder; at first, the elbow bent about square.
constexpr double kMinLean = 0.04, kMaxLean = 0.85, kFarReach = 0.95, kCloseReach = 0.45,
                 kBentReach = 0.72;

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

// The palm's pose: its front face touches the back of the object's rotated bounding box.
Pose palm_pose(const Demonstrator& demonstrator, const Pose& pose) {
  const Eigen::Matrix3d hand = hand_rotation(demonstrator.viewer, pose.position);
  const Eigen::Vector3d normal = hand.col(2);
  const Eigen::Vector3d in_object = pose.rotation.conjugate() * normal;
  const Eigen::Vector3d half = demonstrator.object_size / 2.0;
  const double support = half.cwiseProduct(in_object.cwiseAbs()).sum();
  return Pose{pose.position - support * normal, Eigen::Quaterniond(hand)};
}

Pose compose(const Pose& a, const Pose& b) {
  return Pose{a.position + a.rotation * b.position, a.rotation * b.rotation};
}

Pose model_pose(const mjtNum* pos, const mjtNum* quat) {
  return Pose{Eigen::Vector3d(pos[0], pos[1], pos[2]),
              Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized()};
}

// The held object's visual geoms (group 2 meshes and primitives) in the object mocap frame.
void find_object_geoms(const World& world, const Demonstrator& demonstrator, DemonstratorState& s) {
  const mjModel& m = world.model();
  s.model = &m;
  s.object_geoms.clear();
  s.geom_in_object.clear();
  const int body = world.body_id(demonstrator.object_body);
  const Pose body_in_mocap = model_pose(m.body_pos + 3 * body, m.body_quat + 4 * body);
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_bodyid[g] != body || m.geom_group[g] != 2) continue;
    s.object_geoms.push_back(g);
    s.geom_in_object.push_back(
        compose(body_in_mocap, model_pose(m.geom_pos + 3 * g, m.geom_quat + 4 * g)));
  }
}

// Puts the held object's geoms where the next kinematics pass will (MuJoCo's ray functions read
// mjData's geom poses), and returns the ray against them.
SurfaceRay object_surface(World& world, const DemonstratorState& s, const Pose& object) {
  mjData& d = world.data();
  for (size_t k = 0; k < s.object_geoms.size(); ++k) {
    const int g = s.object_geoms[k];
    const Pose p = compose(object, s.geom_in_object[k]);
    const Eigen::Matrix3d r = p.rotation.toRotationMatrix();
    for (int i = 0; i < 3; ++i) {
      d.geom_xpos[3 * g + i] = p.position[i];
      for (int j = 0; j < 3; ++j) d.geom_xmat[9 * g + 3 * i + j] = r(i, j);
    }
  }
  const mjModel* m = &world.model();
  const mjData* data = &d;
  const std::vector<int>* geoms = &s.object_geoms;
  return [m, data, geoms](const Eigen::Vector3d& from, const Eigen::Vector3d& unit) {
    double best = -1.0;
    for (int g : *geoms) {
      const double t =
          m->geom_type[g] == mjGEOM_MESH
              ? mj_rayMesh(m, data, g, from.data(), unit.data())
              : mju_rayGeom(data->geom_xpos + 3 * g, data->geom_xmat + 9 * g, m->geom_size + 3 * g,
                            from.data(), unit.data(), m->geom_type[g]);
      if (t >= 0.0 && (best < 0.0 || t < best)) best = t;
    }
    return best;
  };
}

FingerChain in_world(const FingerChain& local, const Pose& palm) {
  FingerChain f = local;
  f.knuckle = palm.position + palm.rotation * local.knuckle;
  f.open = palm.rotation * local.open;
  f.closing = palm.rotation * local.closing;
  return f;
}

void close_hand(World& world, const Demonstrator& demonstrator, DemonstratorState& s,
                const Pose& object, const Pose& palm) {
  const Eigen::Quaterniond relative = palm.rotation.conjugate() * object.rotation;
  const Eigen::Vector3d offset = palm.rotation.conjugate() * (object.position - palm.position);
  const bool moved = !s.gripped || relative.angularDistance(s.grip_rotation) > kGripAngleRad ||
                     (offset - s.grip_offset).norm() > kGripShiftM;
  if (moved) {
    if (s.model != &world.model()) find_object_geoms(world, demonstrator, s);
    const SurfaceRay ray = object_surface(world, s, object);
    for (size_t f = 0; f < 5; ++f) s.angles[f] = close_finger(in_world(s.fingers[f], palm), ray);
    s.gripped = true;
    s.grip_rotation = relative;
    s.grip_offset = offset;
  }
  const Eigen::Vector3d up = palm.rotation * Eigen::Vector3d::UnitX();
  for (size_t f = 0; f < 5; ++f) {
    const FingerChain chain = in_world(s.fingers[f], palm);
    const std::array<Eigen::Vector3d, 4> p = finger_points(chain, s.angles[f]);
    for (size_t j = 0; j < 3; ++j) s.phalanges[f][j] = limb_pose(p[j], p[j + 1], up);
    s.hand.fingertips[f] = p[3];
    s.hand.tip_radius[f] = chain.radius[2];
  }
}

void pose_body(const Demonstrator& demonstrator, DemonstratorState& s, const Pose& object,
               const Eigen::Vector3d& wrist) {
  const PersonBuild& b = s.build;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d forward = demonstrator.viewer - *s.stand;
  forward.z() = 0.0;
  if (forward.norm() < 1e-6) forward = -Eigen::Vector3d::UnitX();
  forward.normalize();
  const Eigen::Vector3d left = up.cross(forward);
  StandingPose stand;
  stand.feet = *s.stand;
  stand.seated = s.seated();
  stand.yaw = std::atan2(forward.y(), forward.x());
  s.stool = Pose{stand.feet, Eigen::Quaterniond(Eigen::AngleAxisd(stand.yaw, up))};
  // Lean: the torso stays still while the wrist is within a comfortable band of the shoulder's
  // reach, and leans forward (back) just enough when the wrist leaves it further (nearer), as a
  // person moves the arm first and the body only when the arm cannot follow.
  const double reach = b.upper_arm + b.forearm;
  auto distance = [&](double lean) {
    stand.lean = lean;
    return (standing_pose(b, stand).upper_arm[0].position - wrist).norm();
  };
  auto solve = [&](double target) {  // the lean at which the wrist is `target` away
    double near_lean = kMinLean, far_lean = kMaxLean;  // distance falls as the lean grows
    if (distance(far_lean) > target) return far_lean;
    if (distance(near_lean) < target) return near_lean;
    for (int k = 0; k < 24; ++k) {
      const double mid = 0.5 * (near_lean + far_lean);
      (distance(mid) > target ? near_lean : far_lean) = mid;
    }
    return far_lean;
  };
  double lean = s.lean ? *s.lean : solve(kBentReach * reach);
  if (distance(lean) > kFarReach * reach) lean = solve(kFarReach * reach);
  if (distance(lean) < kCloseReach * reach) lean = solve(kCloseReach * reach);
  s.lean = lean;
  stand.lean = lean;
  // The head turns half-way towards the object.
  const Eigen::Vector3d head = standing_pose(b, stand).head.position + 0.12 * b.scale * up;
  const Eigen::Vector3d look = object.position - head;
  const double horizontal = std::max(0.05, std::hypot(look.dot(forward), look.dot(left)));
  stand.head_pitch = std::clamp(0.6 * std::atan2(-look.z(), horizontal) - lean, -0.4, 0.5);
  stand.head_yaw =
      std::clamp(0.5 * std::atan2(look.dot(left), look.dot(forward)) - stand.twist, -0.6, 0.6);
  s.person = standing_pose(b, stand);
  // The right arm: shoulder fixed on the torso, the elbow down and out (to the person's right).
  const Eigen::Vector3d shoulder = s.person.upper_arm[0].position;
  const ArmIk arm =
      solve_arm_ik(shoulder, wrist, b.upper_arm, b.forearm, -up - 0.1 * left - 0.8 * forward);
  s.person.upper_arm[0] = limb_pose(shoulder, arm.elbow, forward);
  s.person.forearm[0] = limb_pose(arm.elbow, arm.wrist, forward);
  s.hand.shoulder = shoulder;
  s.hand.elbow = arm.elbow;
  s.hand.reached = arm.reached;
}

}  // namespace

std::vector<std::string> demonstrator_body_names(const Demonstrator& demonstrator) {
  const PersonBodies& p = demonstrator.bodies;
  std::vector<std::string> names{p.torso, p.head, demonstrator.hand_mocap_body};
  for (int side = 0; side < 2; ++side) {
    names.push_back(p.upper_arm[side]);
    names.push_back(p.forearm[side]);
    names.push_back(p.leg[side]);
    names.push_back(p.shank[side]);
  }
  for (const auto& finger : demonstrator.state->phalanx_bodies)
    names.insert(names.end(), finger.begin(), finger.end());
  return names;
}

void write_mocap(World& world, const std::string& body, const Pose& pose) {
  const int mocap = world.model().body_mocapid[world.body_id(body)];
  if (mocap < 0) throw Error("body '" + body + "' is not a mocap body").field("demonstrator");
  mjData& d = world.data();
  for (int i = 0; i < 3; ++i) d.mocap_pos[3 * mocap + i] = pose.position[i];
  const Eigen::Quaterniond q = pose.rotation.normalized();
  d.mocap_quat[4 * mocap + 0] = q.w();
  d.mocap_quat[4 * mocap + 1] = q.x();
  d.mocap_quat[4 * mocap + 2] = q.y();
  d.mocap_quat[4 * mocap + 3] = q.z();
}

void pose_demonstrator(World& world, const Demonstrator& demonstrator, const Pose& object_centre) {
  DemonstratorState& s = *demonstrator.state;
  s.palm = palm_pose(demonstrator, object_centre);
  close_hand(world, demonstrator, s, object_centre, s.palm);
  const double h = s.hand_scale;
  s.hand.wrist = s.palm.position + s.palm.rotation * Eigen::Vector3d(0.0, 0.0575 * h, -0.0125 * h);
  pose_body(demonstrator, s, object_centre, s.hand.wrist);
}

void write_demonstrator(World& world, const Demonstrator& demonstrator, bool arm_hidden) {
  const DemonstratorState& s = *demonstrator.state;
  PersonPose person = s.person;
  if (arm_hidden) person.upper_arm[0] = person.forearm[0] = kParked;
  write_person_pose(world, demonstrator.bodies, person);
  write_mocap(world, demonstrator.hand_mocap_body, arm_hidden ? kParked : s.palm);
  if (!s.stool_body.empty()) write_mocap(world, s.stool_body, s.stool);
  for (size_t f = 0; f < 5; ++f)
    for (size_t j = 0; j < 3; ++j)
      write_mocap(world, s.phalanx_bodies[f][j], arm_hidden ? kParked : s.phalanges[f][j]);
}

}  // namespace icub::sim::detail
