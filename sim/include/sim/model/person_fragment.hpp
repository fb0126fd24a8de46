// Person — a kinematic human body for the twin's scenes: the demonstrator of human mode
// (sim/model/demonstrator_fragment.hpp) and bystanders standing or walking in the room
// (SceneSpec::people).
//
// A person is a handful of mocap bodies, one per segment (torso with pelvis, shoulders and neck;
// head with face and hair; each thigh and shank; each upper arm and forearm), all geoms contype 0:
// people are moved by writing mjData::mocap_pos/mocap_quat and never push anything. Segment frames:
// x is the person's forward (facing) direction, y their left, z up; limbs hang along their body's
// −z. The head carries a face (eyes with irises, brows, nose, mouth, ears) and hair; the shirt is a
// procedural texture (sim/objects/procedural_texture.hpp). How a person looks (clothes, skin,
// hair, height, shoulder width) comes from a seed: person_look.
//
// Bystanders are labelled segmentation_id::room (scenery, like the walls): they are neither the
// object nor an occluder of it. The demonstrator is segmentation_id::demonstrator.
//
//   World world(build_scene(spec, {}));   // build_scene adds spec.people (add_people)
//   update_people(world, world.spec().people, world.time());   // each frame, then step/forward
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/model/mjcf_fragment.hpp"
#include "sim/model/pose.hpp"
#include "sim/model/scene_builder.hpp"
#include "sim/objects/procedural_texture.hpp"

namespace icub::sim {

class World;

struct PersonLook {
  Colour skin{0.86, 0.66, 0.54};
  Colour hair{0.25, 0.16, 0.10};
  Colour iris{0.30, 0.20, 0.12};
  Colour trousers{0.15, 0.17, 0.22};
  Colour shoes{0.10, 0.08, 0.07};
  TextureSpec shirt;             // shirt and sleeves
  bool short_sleeves = false;    // forearms bare
  double hair_length = 0.2;      // 0 cropped … 1 down to the shoulders
  double height = 1.72;          // m, floor to the top of the head
  double shoulder_width = 0.40;  // m, between the shoulder joints
};

// A seeded look: same seed, same person; different seeds differ in clothes, skin, hair and build.
PersonLook person_look(std::uint64_t seed);

// Segment lengths of a body of the look's height (m).
struct PersonBuild {
  double scale = 1.0;            // height / 1.72, the size of everything not listed below
  double hip_height = 0.89;      // floor to the hip joints
  double hip_half_width = 0.09;  // hip joint from the body's midline
  double torso_length = 0.48;    // hip joints' centre to the shoulder joints' height
  double shoulder_half_width = 0.20;
  double neck_length = 0.09;  // shoulder height to the head's base
  double upper_arm = 0.29;    // shoulder to elbow
  double forearm = 0.26;      // elbow to wrist
  double leg = 0.82;          // hip to ankle
  double thigh = 0.41;        // hip to knee (the rest of `leg` is the shank)
};
PersonBuild person_build(const PersonLook& look);

// The MuJoCo body names of one person's segments; side 0 is the right, 1 the left.
struct PersonBodies {
  std::string torso, head;
  std::array<std::string, 2> upper_arm, forearm, leg, shank;  // leg: the thigh
};
PersonBodies person_bodies(const std::string& prefix);

// World poses of every segment (each body's origin: torso at the hips' centre, head at the
// neck's top, arms at the shoulder and elbow joints, legs at the hip joints, shanks at the knees).
struct PersonPose {
  Pose torso, head;
  std::array<Pose, 2> upper_arm, forearm, leg, shank;
};

// A standing pose: feet at `feet` (floor point), facing `yaw` about +z; `lean` pitches the torso
// forward about the hips (rad), `head_pitch` / `head_yaw` turn the head relative to the torso;
// `arm_swing[side]` / `leg_swing[side]` swing the limbs forward about their joints (rad), the
// knees straight. `seated`: on a chair of knee height (seated_hip_height) whose seat is centred
// under the hips at `feet`, thighs forward and shanks down to the floor.
struct StandingPose {
  Eigen::Vector3d feet = Eigen::Vector3d::Zero();
  bool seated = false;
  double yaw = 0.0, lean = 0.0, side_lean = 0.0, twist = 0.0;
  double head_pitch = 0.0, head_yaw = 0.0;
  std::array<double, 2> arm_swing{0.0, 0.0}, leg_swing{0.0, 0.0};
};
PersonPose standing_pose(const PersonBuild& build, const StandingPose& stand);
// Floor to the hip joints of a person seated with thighs level and shanks upright.
double seated_hip_height(const PersonBuild& build);

// The bodies, materials and shirt texture of one person, in the `initial` pose (none: parked far
// below the floor until posed). `right_hand` false leaves the right forearm without a hand (the
// demonstrator's hand is its own jointed body, demonstrator_fragment.cpp).
MjcfFragment person_fragment(const std::string& prefix, const PersonLook& look, bool right_hand,
                             const std::optional<PersonPose>& initial = std::nullopt);

// Where a segment's frame goes for a limb from `from` to `to` (its −z along the limb, its x
// towards `forward` as far as the limb allows).
Pose limb_pose(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
               const Eigen::Vector3d& forward);

// Writes the pose's mocap positions and orientations (valid after the next step or forward).
void write_person_pose(World& world, const PersonBodies& bodies, const PersonPose& pose);

// Appends one bystander per spec (prefix "person_<name>", segmentation_id::room), standing at
// the spec's start. Throws icub::Error (field "people[k]...") for a bad spec or a repeated name.
void add_people(BuiltScene& scene, const std::vector<PersonSpec>& people);

// Poses every bystander at `time_s`: a walking person goes from `position` to `walk_to` and
// back at `speed` (turning at each end), legs and arms swinging; the others stand. The motion is
// periodic: time t and t + 2·|walk_to − position| / speed give the same pose.
void update_people(World& world, const std::vector<PersonSpec>& people, double time_s);
// The pose update_people gives one bystander at `time_s` (add_people builds them in the pose
// of time 0).
PersonPose bystander_pose(const PersonSpec& person, double time_s);

}  // namespace icub::sim
