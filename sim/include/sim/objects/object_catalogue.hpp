// ObjectCatalogue — the graspable objects of the twin: what each one is (name, category,
// instance, stable segmentation id), how big and heavy, how slippery, what it looks like.
//
// Four sets live in `models/objects/catalogue.yaml` (parsed with yaml-cpp; errors name the file,
// line and field):
//   - "categorization": 10 categories that differ in SHAPE (bottle, mug, box, can, ball, car,
//     banana, book, duck, hammer), 4 instances each that differ in size, colour and texture,
//     named "<shape>_<instance>" (e.g. "mug_3", "car_2") — the iCubWorld Categorization layout
//     (3 training instances + new instances for the categorization test, docs/datasets.md);
//   - "icubworld1": the 7 objects of iCubWorld 1.0 ("Hello iCubWorld"): bananas, bottle, box,
//     octopus, pig, sponge, turtle, approximated from primitives and generated meshes; each is its
//     own category;
//   - "icwt": the 20 categories of iCubWorld Transformations (book, cellphone, mouse, ...,
//     squeezer), 10 instances each named "<category><N>" (e.g. "mug3", no '_': category names
//     have none), written by tools/catalogue/make_icwt_objects.py, each category with its own
//     product shape, labels and finishes (docs/objects.md). Its "mug" and "book" categories share
//     their names with categorization's: pass the set to categories() and in_category();
//   - "scenery" (kScenerySet): the lab's own things (desk phone, pen case, pot plant, ...), the
//     default table clutter and shelf items, in categories no recognition set uses, so the
//     recognition sets' objects never appear in the backgrounds (docs/objects.md).
// The geometry comes from `shape` (one builder per shape, object_shapes.hpp) with the bounding
// box `size`; the object frame is upright (+z up), x forward (mug handle, car front), origin at
// the centre of the bottom face of the bounding box, so an object rests at z = table top.
//
// Segmentation ids (what CameraRenderer writes for each geom's body): 0 background, 1 robot,
// 2 table, 3 room and clutter, 4 human demonstrator, catalogue objects 10..999 (their `id`, fixed
// in the YAML so adding objects never renumbers old ones), user objects 1000..9999.
//
//   const ObjectCatalogue& cat = ObjectCatalogue::builtin();
//   const ObjectSpec& mug = cat.get("mug_2");                 // unknown → Error with close names
//   for (const ObjectSpec* o : cat.in_category("banana")) ...
//   MjcfFragment f = object_fragment(mug, {.body_name = "obj_mug_2", .position = {0.3, 0, 0.6}});
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/objects/procedural_texture.hpp"

namespace icub::sim {

struct UserMesh;  // user_objects.hpp

namespace segmentation_id {
inline constexpr int background = 0;
inline constexpr int robot = 1;
inline constexpr int table = 2;
inline constexpr int room = 3;          // walls, floor, background boards, clutter
inline constexpr int demonstrator = 4;  // the human hand and forearm of human mode
inline constexpr int first_object = 10;
}  // namespace segmentation_id

// The set of the lab's own things: clutter that names no categories is drawn from it.
inline constexpr const char* kScenerySet = "scenery";

// The finish of a surface as a MuJoCo 2.2 material: specular, shininess and reflectance in 0..1
// (reflectance mirrors the scene only on planes and boxes, so meshes ignore it), alpha < 1 is
// see-through (MuJoCo draws such geoms after the opaque ones). Presets by `finish`:
// matte (paper, cloth), plastic (the default), glossy, metal, glass (alpha 0.35).
struct SurfaceMaterial {
  double specular = 0.3;
  double shininess = 0.3;
  double reflectance = 0;
  double alpha = 1;

  void check() const;  // throws icub::Error naming the field ("specular", "alpha", ...)
};
// A preset by name; throws icub::Error (field "finish") for an unknown name.
SurfaceMaterial material_preset(const std::string& finish);

struct ObjectSpec {
  std::string name;      // unique catalogue name, e.g. "mug_2" or "octopus"
  int id = 0;            // stable segmentation id, ≥ segmentation_id::first_object, unique
  std::string set;       // "categorization", "icubworld1", "icwt", "scenery" or "user"
  std::string category;  // e.g. "mug"; the iCubWorld 1.0 objects are their own category
  int instance = 1;      // 1-based index within the category
  std::string shape;     // geometry builder: see shape_names() in object_shapes.hpp
  Eigen::Vector3d size{0.1, 0.1, 0.1};  // bounding box extents x, y, z in the object frame (m)
  double mass = 0.1;                    // kg, spread over the parts by volume
  double friction = 0.8;                // sliding friction (MuJoCo geom friction[0]), condim 4
  std::map<std::string, double> shape_params;  // shape-specific overrides (defaults per shape)
  TextureSpec texture;                         // main surface: pattern, colours, text, seed
  Colour detail{0.2, 0.2, 0.2};     // caps, wheels, beaks, handles, pages (untextured parts)
  SurfaceMaterial material;         // of the textured parts
  SurfaceMaterial detail_material;  // of the detail-coloured parts
  // User objects (set "user", shape "user_mesh", user_objects.hpp): the mesh read once.
  std::shared_ptr<const UserMesh> user_mesh;

  // Throws icub::Error naming the field (size 0.01..0.5 m, mass 0.005..2 kg, friction 0.05..3,
  // id ≥ 10, known shape and parameters).
  void check() const;
};

class ObjectCatalogue {
 public:
  // Parses a catalogue file; errors carry the file, the line and the field ("objects[3].mass").
  static ObjectCatalogue load(const std::string& path);
  static ObjectCatalogue parse(const std::string& yaml_text, const std::string& source_name);
  // The built-in catalogue (models/objects/catalogue.yaml of the source tree, loaded once), or
  // what install() put in its place.
  static const ObjectCatalogue& builtin();
  static std::string builtin_path();
  // This catalogue plus the objects of a user-object folder (user_objects.hpp); a name or id
  // that repeats one of this catalogue's is an error naming the object's YAML file.
  ObjectCatalogue with_user_objects(const std::string& directory) const;
  // From now on builtin() returns `catalogue` (the built-in objects plus user objects), for the
  // whole process; call before other threads read the catalogue. Earlier references stay valid.
  static void install(ObjectCatalogue catalogue);

  // Lookup by name; an unknown name throws icub::Error listing the closest names.
  const ObjectSpec& get(const std::string& name) const;
  const ObjectSpec& by_id(int id) const;
  bool contains(const std::string& name) const;

  // Category names in catalogue order, of one set ("categorization", "icubworld1", "icwt", ...)
  // or all ("").
  std::vector<std::string> categories(const std::string& set = "") const;
  // Objects of a category (in instance order), optionally restricted to a set.
  std::vector<const ObjectSpec*> in_category(const std::string& category,
                                             const std::string& set = "") const;
  std::vector<const ObjectSpec*> in_set(const std::string& set) const;
  const std::vector<ObjectSpec>& objects() const { return objects_; }

 private:
  std::vector<ObjectSpec> objects_;
};

// Levenshtein distance: the fewest insertions, deletions and substitutions from a to b.
int edit_distance(const std::string& a, const std::string& b);

// Names in `candidates` closest to `name` (edit distance, then shared prefix), at most `count`.
std::vector<std::string> close_names(const std::string& name,
                                     const std::vector<std::string>& candidates, int count = 5);

}  // namespace icub::sim
