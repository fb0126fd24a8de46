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
#include <cstdint>
#include <string>

namespace icub::sim {
class World;
}

namespace icub::sim::detail {

// A person puts the object into the hand differently each time (docs/exploration.md, robot
// mode): upright as described, or turned by half a turn about the wrapping axis (the other face
// against the palm, its top where it was), slanted about the palm's normal, and held nearer one
// end.
struct HandoverVariation {
  bool other_face = false;
  double slant = 0.0;  // rad, about the palm's normal (hand z)
  double slide = 0.0;  // m, the object's centre along the wrapping axis (hand y)
};
constexpr double kMaxHandoverSlant = 0.35;  // rad (20°)
constexpr double kFingerSpan = 0.06;        // m, the closed fingers' width along the wrapping axis

// The variation of one hand-over, drawn from `seed`: either face with even odds, slant
// uniform in ±kMaxHandoverSlant, slide uniform over the middle half of what leaves the fingers on
// the object (none for objects shorter than the fingers' span).
HandoverVariation draw_handover_variation(const Eigen::Vector3d& size, std::uint64_t seed);

// Hand-from-object transform of the object frame (catalogue convention: origin at the centre
// of the bottom face of the bounding box of extents `size`), with the hand-over's variation.
Eigen::Isometry3d handover_grasp(const Eigen::Vector3d& size,
                                 const HandoverVariation& variation = {});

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
