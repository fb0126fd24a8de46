// Tests of the object catalogue: contents (10 shape categories x 4 instances + the 7 iCubWorld 1.0
// objects), unique and stable ids, lookup errors, YAML errors with file and line, and that every
// object compiles in MuJoCo with its mass and, dropped on a floor (and on a box table top), comes
// to rest upright at the height its size says.
#include "sim/objects/object_catalogue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "common/error.hpp"
#include "sim/objects/object_fragment.hpp"
#include "sim/objects/object_shapes.hpp"
#include "sim/objects/procedural_mesh.hpp"
#include "sim/runtime/mujoco_model.hpp"

namespace icub::sim {
namespace {

const ObjectCatalogue& catalogue() {
  return ObjectCatalogue::builtin();
}

TEST(ObjectCatalogue, HasTenShapeCategoriesOfFourInstancesAndTheSevenICubWorldObjects) {
  const std::vector<std::string> categories = catalogue().categories("categorization");
  EXPECT_GE(categories.size(), 10u);
  std::set<std::string> shapes;
  for (const std::string& c : categories) {
    const auto members = catalogue().in_category(c, "categorization");
    EXPECT_GE(members.size(), 4u) << c;
    std::set<std::string> category_shapes;
    for (const ObjectSpec* o : members) category_shapes.insert(o->shape);
    EXPECT_EQ(category_shapes.size(), 1u) << c << ": instances of a category share a shape";
    shapes.insert(*category_shapes.begin());
  }
  EXPECT_EQ(shapes.size(), categories.size()) << "categories differ in shape";
  std::set<std::string> icw;
  for (const ObjectSpec* o : catalogue().in_set("icubworld1")) icw.insert(o->name);
  EXPECT_EQ(icw, (std::set<std::string>{"bananas", "bottle", "box", "octopus", "pig", "sponge",
                                        "turtle"}));
}

TEST(ObjectCatalogue, NamesAndIdsAreUniqueAndFollowTheDocumentedNumbering) {
  std::set<std::string> names;
  std::set<int> ids;
  for (const ObjectSpec& o : catalogue().objects()) {
    EXPECT_TRUE(names.insert(o.name).second) << o.name;
    EXPECT_TRUE(ids.insert(o.id).second) << o.id;
    EXPECT_GE(o.id, segmentation_id::first_object);
    EXPECT_EQ(&catalogue().by_id(o.id), &o);
  }
  // Stable ids: categorization category k (catalogue order) instance i → 10k + i; iCubWorld 201+.
  const std::vector<std::string> categories = catalogue().categories("categorization");
  for (std::size_t k = 0; k < categories.size(); ++k) {
    for (const ObjectSpec* o : catalogue().in_category(categories[k], "categorization")) {
      EXPECT_EQ(o->id, 10 * static_cast<int>(k + 1) + o->instance) << o->name;
      EXPECT_EQ(o->name, o->category + "_" + std::to_string(o->instance));
    }
  }
  EXPECT_EQ(catalogue().get("bottle_1").id, 11);
  EXPECT_EQ(catalogue().get("hammer_4").id, 104);
  EXPECT_EQ(catalogue().get("bananas").id, 201);
  EXPECT_EQ(catalogue().get("turtle").id, 207);
}

TEST(ObjectCatalogue, UnknownNameListsCloseNames) {
  try {
    catalogue().get("mug_9");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("mug_9"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("mug_1"), std::string::npos) << e.what();
  }
  try {
    catalogue().get("octopos");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("octopus"), std::string::npos) << e.what();
  }
  EXPECT_THROW(catalogue().by_id(3), Error);
}

const char* const kGoodObject =
    "objects:\n"
    "  - name: thing_1\n"
    "    id: 10\n"
    "    set: categorization\n"
    "    category: thing\n"
    "    instance: 1\n"
    "    shape: box\n"
    "    size: [0.1, 0.1, 0.1]\n"
    "    mass: 0.1\n"
    "    friction: 0.8\n"
    "    texture: {pattern: solid, base: \"#ff0000\"}\n";

Error parse_error(const std::string& text) {
  try {
    ObjectCatalogue::parse(text, "bad.yaml");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return Error("none");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(ObjectCatalogue, MalformedYamlIsAnErrorNamingFileLineAndField) {
  EXPECT_EQ(ObjectCatalogue::parse(kGoodObject, "good.yaml").objects().size(), 1u);

  Error mass = parse_error(replaced(kGoodObject, "mass: 0.1", "mass: heavy"));
  EXPECT_EQ(mass.file().value_or(""), "bad.yaml");
  EXPECT_EQ(mass.line().value_or(0), 9);
  EXPECT_EQ(mass.field().value_or(""), "objects[0].mass");

  Error range = parse_error(replaced(kGoodObject, "mass: 0.1", "mass: 30"));
  EXPECT_EQ(range.line().value_or(0), 9);
  EXPECT_EQ(range.field().value_or(""), "objects[0].mass");

  Error shape = parse_error(replaced(kGoodObject, "shape: box", "shape: blob"));
  EXPECT_EQ(shape.line().value_or(0), 7);
  EXPECT_NE(shape.message().find("blob"), std::string::npos);

  Error set = parse_error(replaced(kGoodObject, "set: categorization", "set: shelf"));
  EXPECT_EQ(set.field().value_or(""), "objects[0].set");
  EXPECT_NE(set.message().find("'scenery'"), std::string::npos) << set.message();  // lists them
  EXPECT_NE(set.message().find("'shelf'"), std::string::npos) << set.message();

  Error colour = parse_error(replaced(kGoodObject, "#ff0000", "red"));
  EXPECT_EQ(colour.line().value_or(0), 11);
  EXPECT_EQ(colour.field().value_or(""), "objects[0].texture.base");

  Error key = parse_error(replaced(kGoodObject, "friction: 0.8", "friction: 0.8\n    colour: 3"));
  EXPECT_EQ(key.line().value_or(0), 11);
  EXPECT_NE(key.message().find("colour"), std::string::npos);

  Error missing = parse_error(replaced(kGoodObject, "    id: 10\n", ""));
  EXPECT_EQ(missing.field().value_or(""), "objects[0].id");

  Error syntax = parse_error(replaced(kGoodObject, "size: [0.1, 0.1, 0.1]", "size: [0.1, 0.1"));
  EXPECT_EQ(syntax.file().value_or(""), "bad.yaml");
  EXPECT_GT(syntax.line().value_or(0), 0);

  const std::string twice = std::string(kGoodObject) +
                            replaced(replaced(kGoodObject, "objects:\n", ""), "id: 10", "id: 11");
  Error repeated = parse_error(twice);
  EXPECT_NE(repeated.message().find("repeated name"), std::string::npos);
  EXPECT_EQ(repeated.line().value_or(0), 12);

  EXPECT_THROW(ObjectCatalogue::load("/nonexistent/catalogue.yaml"), Error);
}

TEST(ObjectCatalogue, KeysThatAreListsAndTextThatIsNotUtf8AreErrorsNamingTheLine) {
  // Both once escaped as yaml-cpp's exception, or reached the JSON of reports as invalid text.
  Error object_key =
      parse_error(replaced(kGoodObject, "friction: 0.8", "friction: 0.8\n    ? [a]\n    : 1"));
  EXPECT_EQ(object_key.field().value_or(""), "objects[0]");
  EXPECT_EQ(object_key.line().value_or(0), 11);
  EXPECT_EQ(object_key.message(), "expected a key");
  Error texture_key = parse_error(replaced(kGoodObject, "pattern: solid", "[pattern]: solid"));
  EXPECT_EQ(texture_key.field().value_or(""), "objects[0].texture");
  EXPECT_EQ(texture_key.message(), "expected a key");
  Error params_key =
      parse_error(replaced(kGoodObject, "friction: 0.8", "friction: 0.8\n    params: {[a]: 1}"));
  EXPECT_EQ(params_key.field().value_or(""), "objects[0].params");
  Error text = parse_error(replaced(kGoodObject, "thing_1", "thing_\xff"));
  EXPECT_EQ(text.line().value_or(0), 2);
  EXPECT_NE(text.message().find("not UTF-8"), std::string::npos) << text.message();
}

TEST(ObjectShapes, EveryPartIsClosedAndTheObjectFillsItsBoundingBox) {
  for (const ObjectSpec& spec : catalogue().objects()) {
    SCOPED_TRACE(spec.name);
    const std::vector<ObjectPart> parts = build_parts(spec, 32);
    EXPECT_FALSE(parts.empty());
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    std::set<std::string> names;
    double total = 0;
    for (const ObjectPart& p : parts) {
      EXPECT_TRUE(names.insert(p.name).second) << p.name;
      EXPECT_EQ(open_edge_count(p.mesh), 0) << p.name;
      EXPECT_GT(volume(p.mesh), 0) << p.name;
      total += volume(p.mesh);
      lo = lo.cwiseMin(bounds_min(p.mesh));
      hi = hi.cwiseMax(bounds_max(p.mesh));
    }
    EXPECT_LT((hi - lo - spec.size).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(lo.z(), 0.0, 1e-12);  // the origin is the bottom of the bounding box
    EXPECT_NEAR(lo.x() + hi.x(), 0.0, 1e-9);
    EXPECT_NEAR(lo.y() + hi.y(), 0.0, 1e-9);
    // Solid objects fill a good part of their box; a density far from water means a bad builder.
    const double fill = total / spec.size.prod();
    EXPECT_GT(fill, 0.08);
    EXPECT_LE(fill, 1.0 + 1e-9);
  }
  ObjectSpec unknown = catalogue().get("ball_1");
  unknown.shape = "blob";
  EXPECT_THROW(build_parts(unknown, 32), Error);
}

// A floor (plane, or a box "table" top at z = 0) plus the object dropped from 3 cm.
ModelPtr drop_model(const ObjectSpec& spec, bool box_table, VirtualFiles& files) {
  MjcfFragment scene;
  scene.worldbody = box_table
                        ? "  <geom name='table' type='box' size='0.5 0.5 0.02' pos='0 0 -0.02'/>\n"
                        : "  <geom name='floor' type='plane' size='1 1 0.1'/>\n";
  scene.append(object_fragment(spec, {.body_name = "obj_" + spec.name, .position = {0, 0, 0.03}}));
  files.add("scene.xml",
            compose_document(scene, "drop",
                             "<compiler exactmeshinertia='true'/><option timestep='0.002'/>"));
  for (const auto& [name, bytes] : scene.files) files.add(name, bytes);
  return compile_model(files, "scene.xml");
}

struct Rest {
  double mass = 0;
  double height = 0;  // body origin z (the bottom of the bounding box when upright)
  double tilt = 0;    // angle between the body z axis and the world z axis (rad)
  double speed = 0;   // largest |qvel| after 2 s
};

Rest drop(const ObjectSpec& spec, bool box_table) {
  VirtualFiles files;
  ModelPtr model = drop_model(spec, box_table, files);
  DataPtr data = make_data(*model);
  const int body = mj_name2id(model.get(), mjOBJ_BODY, ("obj_" + spec.name).c_str());
  EXPECT_GE(body, 0);
  for (int i = 0; i < 1000; ++i) mj_step(model.get(), data.get());
  Rest r;
  r.mass = model->body_mass[body];
  r.height = data->xpos[3 * body + 2];
  r.tilt = std::acos(std::clamp(data->xmat[9 * body + 8], -1.0, 1.0));
  for (int i = 0; i < model->nv; ++i) r.speed = std::max(r.speed, std::abs(data->qvel[i]));
  return r;
}

TEST(ObjectCatalogue, EveryObjectCompilesWithItsMassAndComesToRestUpright) {
  for (const ObjectSpec& spec : catalogue().objects()) {
    for (bool box_table : {false, true}) {
      SCOPED_TRACE(spec.name + (box_table ? " on a box" : " on a plane"));
      const Rest r = drop(spec, box_table);
      EXPECT_NEAR(r.mass, spec.mass, 1e-6 * spec.mass);
      EXPECT_LT(r.speed, 0.02);
      EXPECT_NEAR(r.height, 0.0, 0.004 + 0.05 * spec.size.z());
      EXPECT_LT(r.tilt, 0.25);  // rests in its catalogue pose (bananas roll ~10° onto their curve)
    }
  }
}

TEST(ObjectCatalogue, TheSameObjectTwiceCoexistsInOneModel) {
  const ObjectSpec& mug = catalogue().get("mug_2");
  MjcfFragment scene = object_fragment(mug, {.body_name = "a", .position = {0, 0, 0}});
  scene.append(
      object_fragment(mug, {.body_name = "b", .position = {0.3, 0, 0}, .variation_seed = 4}));
  VirtualFiles files;
  files.add("scene.xml", compose_document(scene, "two", ""));
  for (const auto& [name, bytes] : scene.files) files.add(name, bytes);
  ModelPtr model = compile_model(files, "scene.xml");
  EXPECT_EQ(model->nbody, 3);
  EXPECT_EQ(model->ntex, 2);
}

TEST(ObjectFragment, BadPlacementOrOptionsAreErrors) {
  const ObjectSpec& ball = catalogue().get("ball_1");
  EXPECT_THROW(object_fragment(ball, {.body_name = ""}), Error);
  EXPECT_THROW(object_fragment(ball, {.body_name = "a b"}), Error);
  EXPECT_THROW(object_fragment(ball, {.body_name = "a"}, {.segments = 2}), Error);
}

TEST(ObjectFragment, VariationSeedChangesTheLookDeterministically) {
  const ObjectSpec& can = catalogue().get("can_1");
  auto texture_of = [&](std::uint64_t seed) {
    const MjcfFragment f = object_fragment(can, {.body_name = "c", .variation_seed = seed});
    for (const auto& [name, bytes] : f.files) {
      if (name == "c_texture.png") return bytes;
    }
    return std::string();
  };
  EXPECT_EQ(texture_of(0), texture_of(0));
  EXPECT_EQ(texture_of(7), texture_of(7));
  EXPECT_NE(texture_of(0), texture_of(7));
  EXPECT_NE(texture_of(7), texture_of(8));
  const ObjectSpec day = vary_object(can, 7);
  EXPECT_NE(day.texture.base.r, can.texture.base.r);
  EXPECT_NEAR(day.texture.base.r, can.texture.base.r, 0.25);
  EXPECT_EQ(day.texture.seed, can.texture.seed);  // the same print on another day
}

}  // namespace
}  // namespace icub::sim
