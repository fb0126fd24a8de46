// lab_fragment — the MJCF of a LabSpec (sim/lab/lab_spec.hpp): every prop as visual-only geoms of
// one static body, kLabBody (the scene labels it `room`), boxes and cylinders with seeded colours,
// textured panels (box meshes whose front face carries the whole texture: monitor screens,
// posters, the whiteboard, the view through a window) and the lights the props bring: a
// directional daylight through each window and a downward light under each lit ceiling panel.
// Lit screens, windows and ceiling panels are emissive. Shelves hold catalogue objects (fixed
// bodies, listed in `object_bodies` so the scene labels them `room`) or seeded books and jars.
//
//   LabPart part = lab_fragment(spec.lab, spec.room);
//   built.fragment.append(part.fragment);
#pragma once

#include <string>
#include <vector>

#include "sim/lab/lab_spec.hpp"
#include "sim/model/mjcf_fragment.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::sim {

// The static body that holds the whole lab (label it `room`).
inline constexpr const char* kLabBody = "lab";

struct LabPart {
  MjcfFragment fragment;
  std::vector<std::string> object_bodies;  // catalogue objects on shelves (scenery)
};

// Throws icub::Error naming the field ("lab.props[2].objects[0]", "lab.photos") for an unknown
// catalogue object or an unusable photo. `object_mesh_segments` as SceneBuildOptions'.
LabPart lab_fragment(const LabSpec& lab, const RoomSpec& room, int object_mesh_segments = 32);

}  // namespace icub::sim
