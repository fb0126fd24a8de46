// object_fragment — turns a catalogue ObjectSpec into an MJCF fragment: one body with its
// geoms, and the meshes, textures and materials they use (OBJ and PNG files for the VFS).
//
// One body per object (name = ObjectPlacement::body_name), so the scene maps every geom of the
// body to the object's segmentation id. Every asset, geom and file name is prefixed by the body
// name, so several objects — even the same catalogue object twice — coexist in one model.
// Geoms:
//   - one per part (object_shapes.hpp): a mesh that is both visual (group 2) and collision (its
//     convex hull in MuJoCo 2.2; a cup's cavity is filled for contacts), condim 4 (torsional
//     friction for grasps), friction (spec.friction, 0.01, 0.001) and an explicit `mass` per geom
//     (spec.mass split by part volume), so MuJoCo's body mass equals spec.mass and the inertia
//     comes from the meshes;
//   - "<body>_foot_<k>": up to 8 massless collision spheres (r 2 mm, group 3 = hidden by default)
//     at the extremes of the object's footprint, reaching 1 mm below the mesh. MuJoCo 2.2 collides
//     a mesh with a box (a table top) through libccd with ONE contact point, so a flat-bottomed
//     mesh rocks forever on a box; the feet rest on dedicated sphere-box/plane contacts. An
//     object standing on a surface therefore rests with its origin ≈ 1 mm above it.
// With `free_joint`, the body gets a <freejoint/>.
// Scene header: MuJoCo's default (legacy) mesh inertia is not exact (docs/tuning.md#mesh-inertia);
// add <compiler exactmeshinertia="true"/> for exact inertias (masses are exact either way, being
// explicit).
// Variation (an acquisition day's look): a non-zero `variation_seed` perturbs the colours
// (hue, saturation, value) and keeps the texture's layout (labels, dots, grain: the same object
// on another day); seed 0 gives the catalogue's look.
//
//   ObjectPlacement at{.body_name = "obj_mug_2", .position = {0.3, 0.0, 0.62}};
//   MjcfFragment f = object_fragment(ObjectCatalogue::builtin().get("mug_2"), at);
//   scene.append(f);
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "sim/model/mjcf_fragment.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {

struct ObjectPlacement {
  std::string body_name;                   // unique in the model, e.g. "obj_mug_2"
  Eigen::Vector3d position{0, 0, 0};       // world position of the object frame origin (m)
  Eigen::Vector4d quaternion{1, 0, 0, 0};  // world orientation, w x y z
  bool free_joint = true;                  // false: the object is fixed to the world
  std::uint64_t variation_seed = 0;        // 0 = catalogue look; else a seeded "day" look
};

struct ObjectFragmentOptions {
  int segments = 32;                 // mesh segments around revolution axes
  int texture_size = 256;            // texture height in pixels (width 2× for wrapped labels)
  double variation_hue_degrees = 6;  // ± hue shift of a variation seed
  double variation_relative = 0.12;  // ± relative saturation/value change of a variation seed

  void check() const;  // throws icub::Error naming the field
};

// The fragment; throws icub::Error for an empty or XML-unsafe body name or bad options.
MjcfFragment object_fragment(const ObjectSpec& spec, const ObjectPlacement& placement,
                             const ObjectFragmentOptions& options = {});

// The spec as seen on a variation day (colours perturbed, texture layout kept); seed 0 = as is.
ObjectSpec vary_object(const ObjectSpec& spec, std::uint64_t variation_seed,
                       const ObjectFragmentOptions& options = {});

}  // namespace icub::sim
