// User objects — a folder of the user's own meshes becomes catalogue entries (set "user", shape
// "user_mesh") usable wherever a built-in object is: scenes, the dataset generator, scenarios.
//
// Folder layout: one YAML file per object (`*.yaml`, read in sorted file-name order) beside its
// mesh (.obj or .stl, mesh_file_reader.hpp) and optional PNG texture:
//   cup.yaml:  mesh: cup.obj            # required, relative to the folder
//              category: cup            # required: lower-case letters, digits, '_'
//              mass: 0.25               # required, kg (0.005..2)
//              texture: cup.png         # optional PNG mapped through the OBJ's vt
//              colour: "#c04020"        # optional surface colour without a texture
//              name: cup_1              # optional; default: the YAML file's stem
//              instance: 1              # optional; default: 1 + earlier objects of the category
//              id: 1003                 # optional; default: 1000 + the file's sorted index
//              scale: 0.001             # optional, mesh units → m: one number or [sx, sy, sz]
//              friction: 0.8            # optional (0.05..3)
//              up_axis: +y              # optional, default +z: the mesh axis pointing up
//              forward_axis: -z         # optional, default +x: the mesh axis pointing forward
// The mesh is rotated (up → +z, forward → +x), scaled and moved so that the centre of its
// bounding box's bottom face is the origin (the catalogue's object frame); its bounding box
// becomes the spec's `size` (each extent 0.01..0.5 m). A clockwise-wound mesh is turned
// outward; it must enclose volume and wind all its triangles alike (MuJoCo refuses a mesh with
// an edge that runs twice in one direction). Collision uses the mesh's convex hull
// (MuJoCo's rule for mesh geoms), so a cup's cavity is filled for contacts.
// Segmentation ids of user objects lie in 1000..9999 (built-ins use 10..999); names or ids that
// repeat, in the folder or with the built-in catalogue, are errors naming the YAML file.
//
//   ObjectCatalogue all = ObjectCatalogue::builtin().with_user_objects("my_objects");
//   use_user_objects("my_objects");   // from now on builtin() includes them (scenes, sessions)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/objects/mesh_file_reader.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/objects/object_shapes.hpp"
#include "sim/objects/procedural_mesh.hpp"

namespace icub::sim {

inline constexpr const char* kUserMeshShape = "user_mesh";
inline constexpr const char* kUserObjectSet = "user";

namespace segmentation_id {
inline constexpr int first_user_object = 1000;
inline constexpr int last_user_object = 9999;
}  // namespace segmentation_id

// What a user object's spec carries besides the catalogue fields (ObjectSpec::user_mesh).
struct UserMesh {
  Mesh mesh;                 // normalised: object frame, metres, bottom centre at the origin
  std::string texture_png;   // the texture file's bytes; empty: a texture from `colour`
  std::string yaml_file;     // where the object was described
  std::string mesh_file;     // the mesh it was read from
  std::string texture_file;  // the texture file, or empty
};

struct UserObjectLimits {
  MeshFileLimits mesh;
  std::uintmax_t max_texture_bytes = 16u << 20;  // 16 MiB
  int max_texture_side = 4096;                   // pixels
  int max_objects = 1000;                        // YAML files in a folder
};

// One object; `default_id` and `default_instance` apply when the YAML gives none. Errors name
// the YAML file and the field (or the mesh/texture file and its line).
ObjectSpec read_user_object(const std::string& yaml_path, int default_id, int default_instance,
                            const UserObjectLimits& limits = {});

// Every object of a folder, in sorted file-name order, ids and instances assigned as above;
// repeated names, ids or (category, instance) pairs are errors naming the later file.
std::vector<ObjectSpec> read_user_objects(const std::string& directory,
                                          const UserObjectLimits& limits = {});

// The single part object_fragment builds for a user mesh (textured surface).
std::vector<ObjectPart> user_mesh_parts(const ObjectSpec& spec);

// Installs ObjectCatalogue::builtin().with_user_objects(directory) for the whole process (call
// before sessions start; calling again with the same folder does nothing).
void use_user_objects(const std::string& directory);

}  // namespace icub::sim
