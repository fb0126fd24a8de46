#include "sim/runtime/world.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/error.hpp"
#include "model/scene_robot.hpp"

namespace icub::sim {
namespace {

const std::string kRoomEntity = "room";

}  // namespace

World::World(const SceneSpec& spec, const SceneBuildOptions& options)
    : World(build_scene(spec, options)) {}

World::World(BuiltScene scene) : scene_(std::move(scene)) {
  model_ = compile_scene(scene_);
  data_ = make_data(*model_);
  index_bodies();
  if (scene_.spec.robot.enabled) robot_ = std::make_unique<Robot>(*model_);
  joint_actuator_.assign(model_->njnt, -1);
  for (int a = model_->nu - 1; a >= 0; --a) {  // the first actuator of a joint wins
    if (model_->actuator_trntype[a] == mjTRN_JOINT)
      joint_actuator_[model_->actuator_trnid[2 * a]] = a;
  }
  for (size_t i = 0; i < scene_.objects.size(); ++i) object_index_[scene_.objects[i].name] = i;
  reset();
}

void World::index_bodies() {
  const mjModel& m = *model_;
  std::unordered_map<std::string, const SegmentationLabel*> labels;
  for (const SegmentationLabel& label : scene_.labels) labels[label.root_body] = &label;
  std::unordered_map<std::string, std::string> entity_of_root;
  if (!scene_.robot_root_body.empty()) entity_of_root[scene_.robot_root_body] = "robot";
  entity_of_root["table"] = "table";
  for (const PlacedObject& object : scene_.objects) entity_of_root[object.body_name] = object.name;

  body_segmentation_.assign(m.nbody, scene_.room_id);
  body_entity_.assign(m.nbody, kRoomEntity);
  for (const auto& [root, label] : labels) {
    if (mj_name2id(&m, mjOBJ_BODY, root.c_str()) < 0) {
      throw Error("the built scene has no body '" + root + "' for its segmentation label");
    }
  }
  for (int b = 1; b < m.nbody; ++b) {  // parents come before their children in MuJoCo
    const int parent = m.body_parentid[b];
    body_segmentation_[b] = body_segmentation_[parent];
    body_entity_[b] = body_entity_[parent];
    const char* name = mj_id2name(&m, mjOBJ_BODY, b);
    if (name == nullptr) continue;
    if (auto it = labels.find(name); it != labels.end()) {
      body_segmentation_[b] = it->second->id;
      auto entity = entity_of_root.find(name);
      body_entity_[b] = entity != entity_of_root.end() ? entity->second : std::string(name);
    }
  }
}

void World::step(int steps) {
  for (int i = 0; i < steps; ++i) {
    if (robot_) robot_->compensate_gravity(*model_, *data_);
    mj_step(model_.get(), data_.get());
    if (step_observer_) step_observer_();
  }
}

void World::step_for(double seconds) {
  const int steps = static_cast<int>(std::ceil(seconds / model_->opt.timestep - 1e-9));
  step(std::max(steps, 0));
}

void World::forward() {
  mj_forward(model_.get(), data_.get());
}

void World::apply_initial_joints() {
  const mjModel& m = *model_;
  for (const auto& [joint, value] : scene_.spec.robot.initial_joints) {
    if (!has_joint(joint)) {
      throw Error("the robot has no joint '" + joint + "'").field("robot.joints." + joint);
    }
    set_joint_position(joint, value);
  }
  if (scene_.spec.robot.look_at && !scene_.robot_root_body.empty()) {
    set_eyes_fixating(*scene_.spec.robot.look_at);
  }
  // Every joint-driven actuator holds the joint where it is.
  for (int a = 0; a < m.nu; ++a) {
    if (m.actuator_trntype[a] == mjTRN_JOINT) {
      data_->ctrl[a] = data_->qpos[m.jnt_qposadr[m.actuator_trnid[2 * a]]];
    }
  }
}

void World::reset() {
  mj_resetData(model_.get(), data_.get());
  apply_initial_joints();
  mj_forward(model_.get(), data_.get());
}

int World::joint_id(const std::string& joint) const {
  const int id = mj_name2id(model_.get(), mjOBJ_JOINT, joint.c_str());
  if (id < 0) throw Error("no joint named '" + joint + "' in the world").field("joint");
  const int type = model_->jnt_type[id];
  if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
    throw Error("joint '" + joint + "' is not a hinge or slide joint").field("joint");
  }
  return id;
}

bool World::has_joint(const std::string& joint) const {
  return mj_name2id(model_.get(), mjOBJ_JOINT, joint.c_str()) >= 0;
}

double World::joint_position(const std::string& joint) const {
  return data_->qpos[model_->jnt_qposadr[joint_id(joint)]];
}

void World::set_joint_position(const std::string& joint, double value) {
  const int id = joint_id(joint);
  data_->qpos[model_->jnt_qposadr[id]] = value;
  data_->qvel[model_->jnt_dofadr[id]] = 0.0;
  if (joint_actuator_[id] >= 0) data_->ctrl[joint_actuator_[id]] = value;
}

int World::actuator_of_joint(int joint) const {
  return joint_actuator_[joint];
}

double World::joint_target(const std::string& joint) const {
  const int id = joint_id(joint);
  const int actuator = actuator_of_joint(id);
  if (actuator < 0) throw Error("joint '" + joint + "' has no actuator").field("joint");
  return data_->ctrl[actuator];
}

void World::set_joint_target(const std::string& joint, double value) {
  const int id = joint_id(joint);
  const int actuator = actuator_of_joint(id);
  if (actuator < 0) throw Error("joint '" + joint + "' has no actuator").field("joint");
  data_->ctrl[actuator] = value;
}

std::vector<std::string> World::joint_names() const {
  std::vector<std::string> names;
  for (int j = 0; j < model_->njnt; ++j) {
    const int type = model_->jnt_type[j];
    const char* name = mj_id2name(model_.get(), mjOBJ_JOINT, j);
    if ((type == mjJNT_HINGE || type == mjJNT_SLIDE) && name != nullptr) names.emplace_back(name);
  }
  return names;
}

std::vector<std::string> World::object_names() const {
  std::vector<std::string> names;
  for (const PlacedObject& object : scene_.objects) names.push_back(object.name);
  return names;
}

const PlacedObject& World::object(const std::string& name) const {
  const auto it = object_index_.find(name);
  if (it == object_index_.end())
    throw Error("no object named '" + name + "' in the world").field("object");
  return scene_.objects[it->second];
}

Pose World::object_pose(const std::string& name) const {
  return body_pose(object(name).body_name);
}

void World::set_object_pose(const std::string& name, const Pose& pose) {
  const int body = body_id(object(name).body_name);
  const int joint = model_->body_jntadr[body];
  if (joint < 0 || model_->jnt_type[joint] != mjJNT_FREE) {
    throw Error("object '" + name + "' has no free joint and cannot be moved").field("object");
  }
  mjtNum* qpos = data_->qpos + model_->jnt_qposadr[joint];
  const Eigen::Quaterniond q = pose.rotation.normalized();
  const double values[7] = {
      pose.position.x(), pose.position.y(), pose.position.z(), q.w(), q.x(), q.y(), q.z()};
  std::copy(values, values + 7, qpos);
  std::fill(data_->qvel + model_->jnt_dofadr[joint], data_->qvel + model_->jnt_dofadr[joint] + 6,
            0.0);
}

int World::body_id(const std::string& body) const {
  const int id = mj_name2id(model_.get(), mjOBJ_BODY, body.c_str());
  if (id < 0) throw Error("no body named '" + body + "' in the world").field("body");
  return id;
}

Pose World::body_pose(const std::string& body) const {
  const int id = body_id(body);
  Pose pose;
  pose.position = Eigen::Vector3d(data_->xpos + 3 * id);
  const mjtNum* q = data_->xquat + 4 * id;
  pose.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return pose;
}

const std::string& World::entity_of_body(int body) const {
  if (body < 0 || body >= model_->nbody) throw Error("body id out of range").field("body");
  return body_entity_[body];
}

std::vector<Contact> World::contacts() const {
  std::vector<Contact> result;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const int body_a = model_->geom_bodyid[c.geom1];
    const int body_b = model_->geom_bodyid[c.geom2];
    Contact contact;
    const char* name_a = mj_id2name(model_.get(), mjOBJ_BODY, body_a);
    const char* name_b = mj_id2name(model_.get(), mjOBJ_BODY, body_b);
    contact.body_a = name_a != nullptr ? name_a : "world";
    contact.body_b = name_b != nullptr ? name_b : "world";
    contact.entity_a = body_entity_[body_a];
    contact.entity_b = body_entity_[body_b];
    contact.position = Eigen::Vector3d(c.pos);
    contact.penetration = -c.dist;
    result.push_back(contact);
  }
  return result;
}

bool World::in_contact(const std::string& a, const std::string& b) const {
  auto is = [](const std::string& name, const std::string& body, const std::string& entity) {
    return name == body || name == entity;
  };
  for (const Contact& c : contacts()) {
    if ((is(a, c.body_a, c.entity_a) && is(b, c.body_b, c.entity_b)) ||
        (is(a, c.body_b, c.entity_b) && is(b, c.body_a, c.entity_a))) {
      return true;
    }
  }
  return false;
}

WorldState World::save_state() const {
  WorldState state;
  state.model_ = model_.get();
  state.data_ = make_data(*model_);
  mj_copyData(state.data_.get(), model_.get(), data_.get());
  return state;
}

void World::restore_state(const WorldState& state) {
  if (!state.data_ || state.model_ != model_.get()) {
    throw Error("restoring a world state that belongs to another world");
  }
  mj_copyData(data_.get(), model_.get(), state.data_.get());
}

KinematicState World::kinematic_state() const {
  const mjModel& m = *model_;
  KinematicState state;
  state.time = data_->time;
  state.qpos.assign(data_->qpos, data_->qpos + m.nq);
  state.mocap_pos.assign(data_->mocap_pos, data_->mocap_pos + 3 * m.nmocap);
  state.mocap_quat.assign(data_->mocap_quat, data_->mocap_quat + 4 * m.nmocap);
  return state;
}

void World::set_kinematic_state(const KinematicState& state) {
  const mjModel& m = *model_;
  if (state.qpos.size() != static_cast<size_t>(m.nq) ||
      state.mocap_pos.size() != static_cast<size_t>(3 * m.nmocap) ||
      state.mocap_quat.size() != static_cast<size_t>(4 * m.nmocap)) {
    throw Error("the kinematic state does not fit this world's model").field("KinematicState");
  }
  std::copy(state.qpos.begin(), state.qpos.end(), data_->qpos);
  std::copy(state.mocap_pos.begin(), state.mocap_pos.end(), data_->mocap_pos);
  std::copy(state.mocap_quat.begin(), state.mocap_quat.end(), data_->mocap_quat);
  update_positions();
}

void World::update_positions() {
  mj_kinematics(model_.get(), data_.get());
  mj_comPos(model_.get(), data_.get());
  mj_camlight(model_.get(), data_.get());
}

}  // namespace icub::sim
