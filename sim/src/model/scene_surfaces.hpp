// Scene surfaces (private to libsim): MJCF materials and textures for the table, floor and walls,
// and the MJCF of the room, the table and the lights. Wood and noise textures are drawn with
// OpenCV from a seed and shipped as PNG bytes (cv::imencode) in the fragment's files.
#pragma once

#include <string>

#include "sim/model/mjcf_fragment.hpp"
#include "sim/model/scene_builder.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::sim::detail {

// A material named `name` (plus its texture, if any) for `surface`. `seed` drives the procedural
// textures. `reflectance` applies in quality mode only (the renderer turns reflections off in speed
// mode anyway).
MjcfFragment surface_material(const std::string& name, const SurfaceSpec& surface, unsigned seed,
                              double reflectance);

// Floor plane and four walls as geoms of the world body (materials "room_floor", "room_walls").
MjcfFragment room_fragment(const RoomSpec& room, unsigned seed);
// Body "table": the top slab (colliding) and four legs (visual only).
MjcfFragment table_fragment(const TableSpec& table, unsigned seed);
// One MuJoCo light per LightSpec.
MjcfFragment lights_fragment(const std::vector<LightSpec>& lights);

// "<x y z>" with full precision, for MJCF attributes.
std::string mjcf_numbers(std::initializer_list<double> values);

}  // namespace icub::sim::detail
