// Person poses (sim/model/person_fragment.hpp): a standing pose from a few angles, and the
// bystanders' walk back and forth.
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "sim/model/person_fragment.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond about(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

void write_mocap(World& world, const std::string& body, const Pose& pose) {
  const int mocap = world.model().body_mocapid[world.body_id(body)];
  if (mocap < 0) throw Error("body '" + body + "' is not a mocap body").field("person");
  mjData& d = world.data();
  for (int i = 0; i < 3; ++i) d.mocap_pos[3 * mocap + i] = pose.position[i];
  const Eigen::Quaterniond q = pose.rotation.normalized();
  d.mocap_quat[4 * mocap + 0] = q.w();
  d.mocap_quat[4 * mocap + 1] = q.x();
  d.mocap_quat[4 * mocap + 2] = q.y();
  d.mocap_quat[4 * mocap + 3] = q.z();
}

}  // namespace

Pose limb_pose(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
               const Eigen::Vector3d& forward) {
  Eigen::Vector3d down = to - from;  // the limb's −z
  if (down.norm() < 1e-9) down = -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z = -down.normalized();
  Eigen::Vector3d x = forward - forward.dot(z) * z;
  if (x.norm() < 1e-6) x = z.unitOrthogonal();
  x.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return Pose{from, Eigen::Quaterniond(r)};
}

double seated_hip_height(const PersonBuild& b) {
  return b.hip_height - b.thigh;
}

PersonPose standing_pose(const PersonBuild& b, const StandingPose& stand) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond yaw = about(stand.yaw, z);
  const Eigen::Vector3d hips =
      stand.feet + (stand.seated ? seated_hip_height(b) : b.hip_height) * z;
  PersonPose pose;
  pose.torso.position = hips;
  pose.torso.rotation =
      yaw * about(stand.twist, z) * about(stand.side_lean, x) * about(stand.lean, y);
  const Eigen::Quaterniond& torso = pose.torso.rotation;
  pose.head.position = hips + torso * ((b.torso_length + b.neck_length) * z);
  pose.head.rotation = torso * about(stand.head_yaw, z) * about(stand.head_pitch, y);
  for (int side = 0; side < 2; ++side) {
    const double outward = side == 0 ? -1.0 : 1.0;  // the right is −y
    const Eigen::Vector3d shoulder(0.0, outward * b.shoulder_half_width,
                                   b.torso_length - 0.035 * b.scale);
    pose.upper_arm[side].position = hips + torso * shoulder;
    // Limbs hang along −z: a rotation about y by −a swings them forward by a.
    pose.upper_arm[side].rotation =
        torso * about(-outward * 0.1, x) * about(-stand.arm_swing[side], y);
    pose.forearm[side].position =
        pose.upper_arm[side].position + pose.upper_arm[side].rotation * (-b.upper_arm * z);
    pose.forearm[side].rotation =
        pose.upper_arm[side].rotation * about(-0.15 - std::max(0.0, stand.arm_swing[side]), y);
    pose.leg[side].position = hips + yaw * Eigen::Vector3d(0.0, outward * b.hip_half_width, 0.0);
    if (stand.seated) {
      // Thighs level and a little apart, shanks upright: a rotation about y by −π/2 swings a
      // hanging limb forward to horizontal.
      pose.leg[side].rotation = yaw * about(outward * 0.12, z) * about(-kPi / 2.0, y);
      pose.shank[side].rotation = yaw * about(outward * 0.12, z);
    } else {
      pose.leg[side].rotation = yaw * about(-stand.leg_swing[side], y);
      pose.shank[side].rotation = pose.leg[side].rotation;
    }
    pose.shank[side].position = pose.leg[side].position + pose.leg[side].rotation * (-b.thigh * z);
  }
  return pose;
}

void write_person_pose(World& world, const PersonBodies& bodies, const PersonPose& pose) {
  write_mocap(world, bodies.torso, pose.torso);
  write_mocap(world, bodies.head, pose.head);
  for (int side = 0; side < 2; ++side) {
    write_mocap(world, bodies.upper_arm[side], pose.upper_arm[side]);
    write_mocap(world, bodies.forearm[side], pose.forearm[side]);
    write_mocap(world, bodies.leg[side], pose.leg[side]);
    write_mocap(world, bodies.shank[side], pose.shank[side]);
  }
}

PersonPose bystander_pose(const PersonSpec& person, double time_s) {
  {
    const PersonBuild build = person_build(person_look(person.look_seed));
    StandingPose stand;
    stand.yaw = person.facing;
    Eigen::Vector2d at = person.position;
    const double length = person.walk_to ? (*person.walk_to - person.position).norm() : 0.0;
    if (length > 1e-6 && person.speed > 0.0) {
      const Eigen::Vector2d along = (*person.walk_to - person.position) / length;
      const double period = 2.0 * length / person.speed;
      const double u = std::fmod(std::max(0.0, time_s), period) / period;  // [0, 1)
      const bool out = u < 0.5;
      at = person.position + along * length * (out ? 2.0 * u : 2.0 - 2.0 * u);
      stand.yaw = out ? std::atan2(along.y(), along.x()) : std::atan2(-along.y(), -along.x());
      // A whole number of strides per round trip keeps the gait periodic with the walk.
      const double stride = 1.3 * build.scale;  // two steps
      const double cycles = std::max(1.0, std::round(2.0 * length / stride));
      const double swing = 0.38 * std::sin(2.0 * kPi * cycles * u);
      stand.leg_swing = {swing, -swing};
      stand.arm_swing = {-0.6 * swing, 0.6 * swing};
      stand.lean = 0.05;
    }
    stand.feet = Eigen::Vector3d(at.x(), at.y(), 0.0);
    return standing_pose(build, stand);
  }
}

void update_people(World& world, const std::vector<PersonSpec>& people, double time_s) {
  for (const PersonSpec& person : people)
    write_person_pose(world, person_bodies("person_" + person.name),
                      bystander_pose(person, time_s));
}

}  // namespace icub::sim
