// Demonstrator — the simplified human of human mode (paper §2.2): a hand (palm, four fingers, a
// thumb) and a forearm that hold a catalogue object from below and move it in front of the robot.
//
// Two mocap bodies (kinematic, moved by writing mjData::mocap_pos/mocap_quat, no joints):
//   - "<name>_object": carries the held object, whose bounding-box centre sits at the mocap
//     origin, so a trajectory pose is the pose of the object's centre;
//   - "<name>_hand": the hand and forearm (segmentation id 4, segmentation_id::demonstrator).
//     The palm holds the object from behind, as seen from the viewer (the robot's eyes): it
//     touches the back of the object's rotated bounding box, its normal towards the viewer, the
//     fingers and thumb wrap round the object's sides and the forearm goes back and down. In the
//     robot's eyes most of the moving pixels are the object's; fingers show at its sides and the
//     hand and forearm where the object is smaller than they are.
// Neither the object nor the hand collides with anything (contype 0): the demonstrator carries
// the object kinematically and must not push the table's objects or the robot.
// The hand can be parked far below the floor (hide_demonstrator_hand) for an occlusion pass.
//
//   BuiltScene built = build_scene(spec, {});
//   Demonstrator demo = add_demonstrator(built, ObjectCatalogue::builtin().get("mug_1"), {});
//   World world(std::move(built));
//   demo.viewer = eyes_position;                                  // whom the object is shown to
//   set_demonstrator_pose(world, demo, pose_of_object_centre);   // then step or forward
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "sim/model/pose.hpp"
#include "sim/model/scene_builder.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {

class World;

struct DemonstratorOptions {
  std::string name = "demonstrator";  // body prefix; the held object's scene name is "held"
  std::string object_scene_name = "held";
  Eigen::Vector3d skin_colour{0.86, 0.66, 0.54};
  Eigen::Vector3d sleeve_colour{0.20, 0.28, 0.45};
  std::uint64_t object_variation_seed = 0;  // the held object's day look (object_fragment.hpp)
  int object_mesh_segments = 32;
  void check() const;  // throws icub::Error naming the bad field
};

struct Demonstrator {
  std::string hand_mocap_body, object_mocap_body, object_body;
  std::string object_scene_name;  // World::object name of the held object
  Eigen::Vector3d object_size = Eigen::Vector3d::Zero();
  // The point the demonstrator shows the object to (the robot's eyes, world frame): the hand is
  // behind the object on the line from this point. Set it once the World exists.
  Eigen::Vector3d viewer{0.0, 0.0, 1.0};
};

// Appends the demonstrator and the held object to a built scene: MJCF, segmentation labels and
// the PlacedObject (not free). A scene object of the same catalogue id is relabelled as scenery
// (room id), so the held object's id is unique in the segmentation.
Demonstrator add_demonstrator(BuiltScene& scene, const ObjectSpec& object,
                              const DemonstratorOptions& options = {});

// Moves the held object's centre to `object_centre` and the hand under it. Positions are valid
// after the next World::step or World::forward.
void set_demonstrator_pose(World& world, const Demonstrator& demonstrator,
                           const Pose& object_centre);

// Parks the hand and forearm out of sight (true) or puts them back under the object (false).
void hide_demonstrator_hand(World& world, const Demonstrator& demonstrator, bool hidden);

}  // namespace icub::sim
