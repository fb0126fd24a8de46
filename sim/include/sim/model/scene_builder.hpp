// SceneBuilder — turns a SceneSpec into one MJCF document plus the files it needs (textures as
// PNG bytes, meshes), ready to compile from memory (MuJoCo's virtual file system).
//
// The document is composed from MjcfFragments (sim/model/mjcf_fragment.hpp): a header (compiler in
// radians, physics time step, <visual> with the off-screen buffer sized for the largest camera and
// the shadow-map size), the room (floor, four walls), the table, the lights, the robot (from its
// URDF, sim/model/robot_fragment.hpp) and the catalogue objects (sim/objects/object_catalogue.hpp),
// including the seeded clutter and the seeded variation of colours, light intensities and object
// poses. The result also says which body subtree gets which segmentation id (catalogue ids:
// background 0, robot, table and room ids, objects by catalogue id), so a renderer can label
// pixels.
//
// Render quality is partly a model property: multisampling (offsamples) and the shadow-map size
// are fixed when the GL context is made, so `SceneBuildOptions::quality` decides them; shadows and
// reflections are switched per frame by the renderer (sim/runtime/camera_renderer.hpp).
//
//   icub::sim::BuiltScene built = icub::sim::build_scene(spec, {});
//   built.fragment.append(extra_markers);            // optional: more bodies (tests, tools)
//   icub::sim::ModelPtr model = icub::sim::compile_scene(built);
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/model/mjcf_fragment.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/runtime/mujoco_model.hpp"

namespace icub::sim {

enum class RenderQuality {
  speed,    // no shadows, no reflections, no multisampling: several times faster on llvmpipe
  quality,  // shadows (4096² map), reflections, 4× multisampling
};

struct SceneBuildOptions {
  RenderQuality quality = RenderQuality::speed;
  // Off-screen buffer size, the largest image any renderer of this model can produce.
  // 0: the larger of the eye-camera resolution and `minimum_offscreen_*`.
  int offscreen_width = 0;
  int offscreen_height = 0;
  int minimum_offscreen_width = 640;  // so 640×480 renders work on a 320×240-camera scene
  int minimum_offscreen_height = 480;
  // Mesh segments around the axes of the catalogue objects (ObjectFragmentOptions::segments):
  // llvmpipe's cost per frame grows with the triangle count, so fewer segments render faster.
  int object_mesh_segments = 32;
  void check() const;  // throws icub::Error naming the bad field
};

// Segmentation label of a body subtree: every body at or below `root_body` (unless a deeper
// label applies) is labelled `id`. Geoms of the world body are labelled `room_id`.
struct SegmentationLabel {
  std::string root_body;
  int id = 0;
};

// An object as placed in the built scene.
struct PlacedObject {
  std::string name;            // instance name in the scene (SceneObjectSpec::name or clutter_<k>)
  std::string catalogue_name;  // catalogue entry
  std::string body_name;       // its root body in the MJCF
  int segmentation_id = 0;     // catalogue object id
  bool free = true;            // has a free joint
};

struct BuiltScene {
  SceneSpec spec;  // the spec after variation (what was actually built)
  std::string model_name;
  std::string header;     // <compiler>, <option>, <visual>, <size> ...
  MjcfFragment fragment;  // everything else, including the files
  std::vector<SegmentationLabel> labels;
  std::vector<PlacedObject> objects;
  std::string robot_root_body;  // empty if the scene has no robot
  int room_id = 0;              // id of the world body's geoms (floor, walls)

  std::string document() const;  // the whole MJCF text
};

// Builds the scene. Throws icub::Error naming the spec field for unknown catalogue objects, a
// missing URDF, clutter that does not fit on the table, ...
BuiltScene build_scene(const SceneSpec& spec, const SceneBuildOptions& options);

// Compiles a built scene from memory. MuJoCo's complaints become icub::Error (file "<model>.xml").
ModelPtr compile_scene(const BuiltScene& scene);

// Segmentation ids of the scene's fixed parts (catalogue ids of sim/objects/object_catalogue.hpp).
struct SceneIds {
  int background;
  int robot;
  int table;
  int room;
};
SceneIds scene_ids();

}  // namespace icub::sim
