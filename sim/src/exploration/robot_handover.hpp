// Robot hand-over (private to libsim, used by robot_session.cpp): where a catalogue object sits
// in the iCub's right hand when a person hands it over for a side grasp.
//
// Hand DH frame (Robot::palm_pose): x along the fingers, z out of the palm. The object's
// smallest extent goes along z (across the palm, what the fingers must wrap), its largest along
// y (the axis the fingers curl around, as for a bottle) and the middle one along x; its centre
// sits 3 cm from the palm centre towards the wrist and 3 mm off the palm surface.
//
//   Eigen::Isometry3d hand_from_object = handover_grasp(spec.size);
//   Eigen::Isometry3d object = palm * hand_from_object;   // object frame: bottom-face centre
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace icub::sim {
class World;
}

namespace icub::sim::detail {

// Hand-from-object transform of the object frame (catalogue convention: origin at the centre
// of the bottom face of the bounding box of extents `size`).
Eigen::Isometry3d handover_grasp(const Eigen::Vector3d& size);

// The object's bounding-box centre in its own frame.
inline Eigen::Vector3d box_centre(const Eigen::Vector3d& size) {
  return Eigen::Vector3d(0.0, 0.0, 0.5 * size.z());
}

// Moves the free scene objects (the day's clutter) standing under the hand's exploration box
// (its x-y footprint grown by `margin`) to free spots on the far half of the table, at least
// `spacing` from every other object, so that the held object cannot knock them over. Objects
// for which no spot is found stay. Returns how many were moved.
int clear_table_under(World& world, const Eigen::AlignedBox3d& workspace, const std::string& keep,
                      double margin = 0.15, double spacing = 0.12);

}  // namespace icub::sim::detail
