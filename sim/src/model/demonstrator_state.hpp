// The demonstrator's run-time state and posing (private to libsim; the public API is
// sim/model/demonstrator_fragment.hpp): the mocap slots of its bodies, the held object's geoms
// the fingers are closed round, and the last pose, kept so the arm can be parked and put back.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "model/finger_grip.hpp"
#include "sim/model/demonstrator_fragment.hpp"

namespace icub::sim::detail {

inline Pose parked() {
  return Pose{Eigen::Vector3d(0.0, 0.0, -20.0), Eigen::Quaterniond::Identity()};
}
inline PersonPose parked_person() {
  PersonPose p;
  p.torso = p.head = parked();
  p.upper_arm = p.forearm = p.leg = p.shank = {parked(), parked()};
  return p;
}
inline std::array<std::array<Pose, 3>, 5> parked_fingers() {
  std::array<std::array<Pose, 3>, 5> f;
  for (auto& finger : f) finger = {parked(), parked(), parked()};
  return f;
}

struct DemonstratorState {
  PersonBuild build;
  double hand_scale = 1.0;
  std::array<FingerChain, 5> fingers;  // in the hand frame
  std::array<std::array<std::string, 3>, 5> phalanx_bodies;
  std::optional<Eigen::Vector3d> stand;  // the floor point, fixed at the first pose
  std::optional<double> lean;            // the torso's lean, kept while the arm can follow
  std::string stool_body;                // "<name>_stool", empty when standing
  bool seated() const { return !stool_body.empty(); }

  // The held object's visual geoms and their poses in the object mocap frame (first pose).
  const mjModel* model = nullptr;
  std::vector<int> object_geoms;
  std::vector<Pose> geom_in_object;

  // The grip: finger angles for the object's pose relative to the hand, kept while that pose
  // changes little (closing the fingers casts a few hundred rays).
  bool gripped = false;
  Eigen::Quaterniond grip_rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d grip_offset = Eigen::Vector3d::Zero();
  std::array<std::array<double, 3>, 5> angles{};

  // The last pose set (until the first: far below the floor, where the MJCF puts the bodies).
  PersonPose person = parked_person();
  Pose palm = parked();
  Pose stool = parked();  // its floor point, turned as the person
  std::array<std::array<Pose, 3>, 5> phalanges = parked_fingers();
  DemonstratorHand hand;
};

// Every body of the person (segments, hand, phalanges), for the segmentation labels.
std::vector<std::string> demonstrator_body_names(const Demonstrator& demonstrator);

void write_mocap(World& world, const std::string& body, const Pose& pose);

// Computes the person's pose for the object at `object_centre` (its mocap already written).
void pose_demonstrator(World& world, const Demonstrator& demonstrator, const Pose& object_centre);

// Writes the last computed pose; `arm_hidden` parks the right arm, hand and fingers instead.
void write_demonstrator(World& world, const Demonstrator& demonstrator, bool arm_hidden);

}  // namespace icub::sim::detail
