// World — one simulated table-top scene: the immutable compiled model and its mutable state.
//
// As in MuJoCo itself, the model (mjModel, built once from a SceneSpec by
// sim/model/scene_builder.hpp) never changes while used; everything that moves lives in the World's
// mjData. Several Worlds may share nothing and run in parallel. The World gives names to MuJoCo's
// indices: joints and their position actuators by (official iCub) joint name, catalogue objects by
// their scene name, bodies by name, and the segmentation id of every body (catalogue ids: 0
// background, robot, table, room, objects; see SceneIds). All random choices (clutter, variation)
// come from the spec's seeds, so two Worlds built from one spec are identical, step for step, on
// one machine.
//
//   icub::sim::World world(icub::sim::load_scene_spec(icub::sim::default_scene_path()));
//   world.set_joint_target("neck_pitch", -0.3);
//   world.step_for(0.5);
//   icub::sim::Pose mug = world.object_pose("mug");
//   bool touching = world.in_contact("mug", "table");
//   icub::sim::WorldState saved = world.save_state();   // mj_copyData; restore_state(saved)
//   icub::sim::KinematicState pose = world.kinematic_state();  // qpos + mocap poses only
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/model/pose.hpp"
#include "sim/model/scene_builder.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/runtime/mujoco_model.hpp"
#include "sim/runtime/robot.hpp"

namespace icub::sim {

// One active contact, named at two levels: the MuJoCo bodies and the scene entities
// ("robot", "table", "room" or an object's scene name).
struct Contact {
  std::string body_a, body_b;
  std::string entity_a, entity_b;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame, m
  double penetration = 0.0;                            // m (positive: overlapping)
};

// A full copy of the simulation state (mjData), for rewinding and determinism tests.
class WorldState {
 public:
  double time() const { return data_->time; }

 private:
  friend class World;
  const mjModel* model_ = nullptr;  // the model the state belongs to
  DataPtr data_;
};

// The positions alone (joint coordinates, mocap poses) and the time they belong to: enough to
// render the world as it was, e.g. the sub-frames of a camera exposure
// (sim/camera/motion_blur.hpp).
struct KinematicState {
  double time = 0.0;
  std::vector<double> qpos, mocap_pos, mocap_quat;
};

class World {
 public:
  // Builds and compiles the scene, then resets it (initial joints, head looking at the table).
  explicit World(const SceneSpec& spec, const SceneBuildOptions& options = {});
  // From an already built scene (e.g. with extra fragments appended by a test or a tool).
  explicit World(BuiltScene scene);

  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel& model() const { return *model_; }
  // For the few run-time switches MuJoCo 2.2 keeps in mjModel (the hand controller's weld
  // fallback turns an equality on: eq_active, eq_data). Nothing else may change the model.
  mjModel& mutable_model() { return *model_; }
  const mjData& data() const { return *data_; }
  mjData& data() { return *data_; }  // for controllers and renderers that call MuJoCo directly
  const BuiltScene& scene() const { return scene_; }
  const SceneSpec& spec() const { return scene_.spec; }

  // The robot's view (joint groups, cameras, hands), or nullptr for a scene without a robot.
  const Robot* robot() const { return robot_.get(); }

  // Time. With a robot, every step first applies its gravity compensation (MuJoCo 2.2 has none
  // built in; without it the position servos sag below their targets, sim/runtime/robot.hpp).
  void step(int steps = 1);
  void step_for(double seconds);  // whole steps, at least the given time
  // Called after every step, e.g. by a live view that paces the twin to the wall clock and
  // shows the robot mid-action; it must not change the state. Empty: none.
  void set_step_observer(std::function<void()> observer) { step_observer_ = std::move(observer); }
  void forward();  // recompute positions etc. after editing the state (mj_forward)
  void reset();    // back to the initial state (time 0, initial joints, objects)
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  // Joints by name (hinge/slide: one coordinate). Targets are the joint's position actuator.
  bool has_joint(const std::string& joint) const;
  double joint_position(const std::string& joint) const;
  void set_joint_position(const std::string& joint, double value);  // also sets its target
  double joint_target(const std::string& joint) const;
  void set_joint_target(const std::string& joint, double value);
  std::vector<std::string> joint_names() const;  // hinge and slide joints, in model order

  // Puts the head (neck_pitch, neck_yaw) and the eyes (eyes_tilt, l_eye_pan, r_eye_pan) at once
  // — no motion — where both eye cameras look at `target`, within the joint limits, preferring
  // the neck to the eyes and symmetric vergence; the joints' targets follow. Returns the larger
  // remaining angle between either eye's optical axis and the target (rad). For reset poses and
  // tools; the moving (minimum-jerk) gaze is the gaze controller's job.
  double set_eyes_fixating(const Eigen::Vector3d& target);

  // Objects by scene name.
  std::vector<std::string> object_names() const;
  const PlacedObject& object(const std::string& name) const;
  // World pose of the object frame (the centre of its bottom face,
  // sim/objects/object_catalogue.hpp).
  Pose object_pose(const std::string& name) const;
  // Moves a free object (and zeroes its velocity); positions are valid after forward() or a step.
  void set_object_pose(const std::string& name, const Pose& pose);

  // Bodies.
  int body_id(const std::string& body) const;  // throws icub::Error for an unknown name
  Pose body_pose(const std::string& body) const;
  // "robot", "table", "room" or the object's scene name, for a MuJoCo body id.
  const std::string& entity_of_body(int body) const;
  int segmentation_id_of_body(int body) const { return body_segmentation_[body]; }
  const std::vector<int>& body_segmentation_ids() const { return body_segmentation_; }

  // Contacts. `a` and `b` are entity names or body names.
  std::vector<Contact> contacts() const;
  bool in_contact(const std::string& a, const std::string& b) const;

  WorldState save_state() const;
  void restore_state(const WorldState& state);
  // Positions only: set_kinematic_state writes qpos and the mocap poses (velocities, controls and
  // time untouched) and recomputes the position-dependent quantities a renderer reads (bodies,
  // geoms, cameras, lights: mj_kinematics, mj_comPos, mj_camlight); contacts are left as they
  // were. Restoring the state that was read before gives the same positions bit for bit.
  KinematicState kinematic_state() const;
  void set_kinematic_state(const KinematicState& state);
  void update_positions();  // the position stage alone, after editing qpos or mocap poses

 private:
  void index_bodies();
  int joint_id(const std::string& joint) const;
  int actuator_of_joint(int joint) const;  // -1 if the joint has no actuator
  void apply_initial_joints();

  BuiltScene scene_;
  ModelPtr model_;
  DataPtr data_;
  std::vector<int> body_segmentation_;    // per body
  std::vector<std::string> body_entity_;  // per body
  std::vector<int> joint_actuator_;       // per joint, -1: none
  std::unordered_map<std::string, size_t> object_index_;
  std::unique_ptr<Robot> robot_;
  std::function<void()> step_observer_;
};

}  // namespace icub::sim
