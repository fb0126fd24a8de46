// Demonstrator — the person of human mode (paper §2.2) who holds a catalogue object in front of
// the robot and moves it: a whole person (sim/model/person_fragment.hpp: torso, head with a face
// and hair, legs, arms) whose right hand holds the object.
//
// Mocap bodies (kinematic, moved by writing mjData::mocap_pos/mocap_quat, no joints, contype 0):
//   - "<name>_object": carries the held object, whose bounding-box centre sits at the mocap
//     origin, so a trajectory pose is the pose of the object's centre;
//   - "<name>_hand": the palm, held behind the object as seen from the viewer (the robot's
//     eyes): its front face touches the back of the object's rotated bounding box, its normal
//     towards the viewer; "<name>_finger_<f>_<j>": phalanx j of finger f (f 0–3 the fingers,
//     4 the thumb), closed round the object's actual surface (rays cast at the held object's
//     geoms, model/finger_grip.hpp): the fingers wrap its side on the person's left, the thumb
//     the side on their right;
//   - the person's segments ("<name>_torso", "<name>_head", ... person_bodies(name)): the
//     person sits on a stool ("<name>_stool", scenery) at `Demonstrator::stand_at` (or stands
//     there, `DemonstratorOptions::seated` false) facing the viewer, leans forward from the hips
//     as far as the object is away (the shoulder then stays within reach), turns the torso and
//     head a little towards it, and the right arm reaches the hand by two-link inverse
//     kinematics (sim/model/arm_ik.hpp) with the elbow down and out.
// Everything of the person is segmentation id 4 (segmentation_id::demonstrator). In the robot's
// eyes most of the moving pixels near the object are the object's; the fingers show at its
// sides, the hand and the forearm where the object is smaller than they are, the arm and the
// body behind and below it.
// The arm and hand can be parked far below the floor (hide_demonstrator_hand) for an occlusion
// pass.
//
//   BuiltScene built = build_scene(spec, {});
//   Demonstrator demo = add_demonstrator(built, ObjectCatalogue::builtin().get("mug_1"), {});
//   World world(std::move(built));
//   demo.viewer = eyes_position;                                  // whom the object is shown to
//   demo.stand_at = Eigen::Vector3d(0.85, 0.0, 0.0);              // optional: where to stand
//   set_demonstrator_pose(world, demo, pose_of_object_centre);   // then step or forward
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sim/model/person_fragment.hpp"
#include "sim/model/pose.hpp"
#include "sim/model/scene_builder.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {

class World;

namespace detail {
struct DemonstratorState;  // the bodies' mocap slots and the last grip (demonstrator_fragment.cpp)
}

struct DemonstratorOptions {
  std::string name = "demonstrator";  // body prefix; the held object's scene name is "held"
  std::string object_scene_name = "held";
  std::uint64_t look_seed = 1;              // who demonstrates: person_look(look_seed)
  std::optional<PersonLook> look;           // an explicit look instead of the seed's
  std::uint64_t object_variation_seed = 0;  // the held object's day look (object_fragment.hpp)
  int object_mesh_segments = 32;
  // Seated on a stool of knee height: the robot's eyes are about 0.94 m above the floor, which
  // is a standing adult's hip height, so a standing person shows the robot their belly and legs;
  // seated, their torso and face are behind the object, as in the real sets' frames
  // (docs/exploration.md#the-demonstrator-sits). Human mode's depth cue keeps them standing.
  bool seated = true;
  void check() const;  // throws icub::Error naming the bad field
};

struct Demonstrator {
  std::string hand_mocap_body, object_mocap_body, object_body;
  std::string object_scene_name;  // World::object name of the held object
  Eigen::Vector3d object_size = Eigen::Vector3d::Zero();
  // The point the demonstrator shows the object to (the robot's eyes, world frame): the hand is
  // behind the object on the line from this point. Set it once the World exists.
  Eigen::Vector3d viewer{0.0, 0.0, 1.0};
  // The floor point the person stands at, or under the hips when seated (world frame, z
  // ignored). Unset: 0.4 m behind the object's first pose, as seen from the viewer.
  std::optional<Eigen::Vector3d> stand_at;
  PersonLook look;
  PersonBodies bodies;
  std::shared_ptr<detail::DemonstratorState> state;  // shared by copies of this Demonstrator
};

// Appends the demonstrator and the held object to a built scene: MJCF, segmentation labels and
// the PlacedObject (not free). A scene object of the same catalogue id is relabelled as scenery
// (room id), so the held object's id is unique in the segmentation.
Demonstrator add_demonstrator(BuiltScene& scene, const ObjectSpec& object,
                              const DemonstratorOptions& options = {});

// Moves the held object's centre to `object_centre`, closes the hand round it and poses the
// person. Positions are valid after the next World::step or World::forward.
void set_demonstrator_pose(World& world, const Demonstrator& demonstrator,
                           const Pose& object_centre);

// Parks the arm and hand out of sight (true) or puts them back where they were (false).
void hide_demonstrator_hand(World& world, const Demonstrator& demonstrator, bool hidden);

// Where a demonstrator stands to show objects around `middle` to `viewer` (a floor point, for
// Demonstrator::stand_at): 0.45 m behind `middle` as seen from the viewer (the chest about
// 0.35 m behind the object, beyond the depth cue's two 0.12 m bands of the nearest blob), past the
// far edge of the scene's table when there is one (the person leans over it to reach the nearer
// part), and a shoulder's width to their left, so that they hold the object in front of their right
// shoulder: the forearm then points at the viewer, mostly behind the object, as people show things.
Eigen::Vector3d demonstrator_stand_point(const SceneSpec& spec, const Eigen::Vector3d& viewer,
                                         const Eigen::Vector3d& middle);

// Where the palm's wrist end and the fingertips are in the pose last set (world frame), for
// tests and pictures.
struct DemonstratorHand {
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 5> fingertips{};  // axis ends of the last phalanges; 4 the thumb
  std::array<double, 5> tip_radius{};
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero(), elbow = Eigen::Vector3d::Zero();
  bool reached = false;  // the arm reaches the wrist
};
DemonstratorHand demonstrator_hand(const Demonstrator& demonstrator);

}  // namespace icub::sim
