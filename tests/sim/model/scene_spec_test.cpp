// SceneSpec YAML reader and SceneBuilder: fields read, strictness (unknown keys, types, lengths),
// errors naming file/line/field, seeded clutter and variation, the default scene.
#include "sim/model/scene_spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "common/error.hpp"
#include "sim/model/scene_builder.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/runtime/world.hpp"
#include "support/scene_parse_error.hpp"

namespace icub::sim {
namespace {

std::string parse_error(const std::string& yaml) {
  return icub::testing::scene_parse_error(yaml);
}

TEST(SceneSpec, ReadsEveryField) {
  const SceneSpec spec = parse_scene_spec(R"(
name: lab
timestep: 0.001
table: {position: [0.5, 0.1], size: [0.7, 1.2], height: 0.7, thickness: 0.04,
        surface: {colour: [0.1, 0.2, 0.3], texture: noise, texture_scale: 0.2}}
room: {floor: {texture: plain}, walls: {colour: [1, 1, 1]}, half_extent: 3, wall_height: 2}
lights:
  - {position: [1, 2, 3], direction: [0, 0, -2], intensity: 0.4, colour: [1, 0.9, 0.8], cast_shadow: false}
objects:
  - {catalogue: mug_1, pose: [0.4, 0.0]}
  - {name: tilted, catalogue: box_1, pose: [0.5, 0.1, 0.8, 0, 1, 0, 0], free: false}
clutter: {count: 2, seed: 9, categories: [ball, can], margin: 0.03}
robot: {urdf: robot.urdf, camera: {width: 640, height: 480, fx: 440}, joints: {neck_pitch: -0.2},
        look_at: [0.4, 0, 0.7]}
variation: {seed: 3, light_intensity: 0.1, colour: 0.05, object_position: 0.01, object_yaw: 0.2,
            object_look: true}
)",
                                          "/data/scenes/lab.yaml");
  EXPECT_EQ(spec.name, "lab");
  EXPECT_EQ(spec.source_file, "/data/scenes/lab.yaml");
  EXPECT_DOUBLE_EQ(spec.timestep, 0.001);
  EXPECT_EQ(spec.table.position, Eigen::Vector2d(0.5, 0.1));
  EXPECT_DOUBLE_EQ(spec.table.height, 0.7);
  EXPECT_EQ(spec.table.surface.texture, "noise");
  EXPECT_EQ(spec.room.floor.texture, "plain");
  EXPECT_DOUBLE_EQ(spec.room.half_extent, 3.0);
  ASSERT_EQ(spec.lights.size(), 1u);
  EXPECT_FALSE(spec.lights[0].cast_shadow);
  EXPECT_DOUBLE_EQ(spec.lights[0].intensity, 0.4);
  ASSERT_EQ(spec.objects.size(), 2u);
  EXPECT_EQ(spec.objects[0].name, "mug_1");  // defaults to the catalogue name
  EXPECT_TRUE(spec.objects[0].on_table);
  EXPECT_EQ(spec.objects[1].name, "tilted");
  EXPECT_FALSE(spec.objects[1].free);
  EXPECT_NEAR(spec.objects[1].orientation.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))),
              0.0, 1e-12);
  EXPECT_EQ(spec.clutter.count, 2);
  EXPECT_EQ(spec.clutter.categories, (std::vector<std::string>{"ball", "can"}));
  EXPECT_EQ(spec.robot.urdf_path, "/data/scenes/robot.urdf");  // relative to the scene file
  EXPECT_EQ(spec.robot.camera_width, 640);
  EXPECT_DOUBLE_EQ(*spec.robot.camera_fx, 440.0);
  ASSERT_EQ(spec.robot.initial_joints.size(), 1u);
  EXPECT_EQ(spec.robot.initial_joints[0].first, "neck_pitch");
  EXPECT_EQ(*spec.robot.look_at, Eigen::Vector3d(0.4, 0, 0.7));
  EXPECT_EQ(spec.variation.seed, 3u);
  EXPECT_TRUE(spec.variation.object_look);
}

TEST(SceneSpec, ErrorsNameFileLineAndField) {
  const std::string bad_pose = R"(objects:
  - {catalogue: mug_1, pose: [0.4, 0.0]}
  - {catalogue: box_1, pose: [0.5, 0.1, 0.8, 1]}
)";
  EXPECT_EQ(parse_error(bad_pose), "scene.yaml:3: objects[1].pose: expected 2, 3 or 7 numbers");
  EXPECT_EQ(parse_error("table:\n  height: tall\n"),
            "scene.yaml:2: table.height: expected a number, got 'tall'");
  EXPECT_EQ(parse_error("lights:\n  - {position: [0, 0, 2], direction: [0, 0, 0]}\n"),
            "scene.yaml:2: lights[0].direction: must not be zero");
  EXPECT_EQ(parse_error("objects:\n  - {pose: [0.4, 0]}\n"),
            "scene.yaml:2: objects[0].catalogue: missing (the catalogue object name)");
  // A YAML syntax error carries the line too.
  EXPECT_NE(parse_error("table: {height: 0.6\nroom: [\n").find("scene.yaml:"), std::string::npos);
  EXPECT_EQ(
      parse_error("table: {enabled: false}\nobjects:\n  - {catalogue: mug_1, pose: [0.4, 0]}\n"),
      "scene.yaml: objects[0].pose: [x, y] stands the object on the table, but the scene has "
      "no table: give x, y, z");
  // Range checks after reading name the field (and the file).
  EXPECT_EQ(parse_error("table: {height: -1}\n"),
            "scene.yaml:1: table.height: must lie in (0, 3), got -1");
  EXPECT_EQ(parse_error("table: {surface: {texture: marble}}\n"),
            "scene.yaml: table.surface.texture: unknown texture 'marble' (plain, checker, wood or "
            "noise)");
  EXPECT_NE(parse_error("objects:\n  - {catalogue: mug_1}\n  - {catalogue: mug_1}\n")
                .find("objects[1].name: object name 'mug_1' is used twice"),
            std::string::npos);
}

TEST(SceneSpec, UnknownKeysAreErrors) {
  EXPECT_EQ(parse_error("tabel: {height: 0.6}\n"), "scene.yaml:1: tabel: unknown key (typo?)");
  EXPECT_EQ(parse_error("table:\n  hieght: 0.6\n"),
            "scene.yaml:2: table.hieght: unknown key (typo?)");
  EXPECT_EQ(parse_error("robot:\n  camera: {width: 320, heigth: 240}\n"),
            "scene.yaml:2: robot.camera.heigth: unknown key (typo?)");
  EXPECT_EQ(parse_error("objects:\n  - {catalogue: mug_1, colour: red}\n"),
            "scene.yaml:2: objects[0].colour: unknown key (typo?)");
}

TEST(SceneSpec, MissingFileIsAnError) {
  try {
    load_scene_spec("/no/such/scene.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/no/such/scene.yaml");
  }
}

TEST(SceneSpec, DefaultSceneLoadsAndBuilds) {
  const SceneSpec spec = load_scene_spec(default_scene_path());
  EXPECT_EQ(spec.name, "tabletop");
  EXPECT_GE(spec.objects.size(), 3u);
  EXPECT_TRUE(spec.robot.enabled);
  const BuiltScene built = build_scene(spec, {});
  EXPECT_EQ(built.objects.size(), spec.objects.size());
  const std::string xml = built.document();
  EXPECT_NE(xml.find("offwidth=\"640\" offheight=\"480\""), std::string::npos);
  EXPECT_NE(xml.find("angle=\"radian\""), std::string::npos);
  EXPECT_NE(xml.find("offsamples=\"0\""), std::string::npos);  // speed mode: no multisampling
  const BuiltScene nice = build_scene(spec, {.quality = RenderQuality::quality});
  EXPECT_NE(nice.document().find("offsamples=\"4\""), std::string::npos);
  EXPECT_NE(nice.document().find("shadowsize=\"4096\""), std::string::npos);
}

TEST(SceneBuilder, UnknownCatalogueObjectNamesTheField) {
  SceneSpec spec;
  spec.robot.enabled = false;
  spec.objects.push_back({.name = "x", .catalogue_name = "mug_77"});
  try {
    build_scene(spec, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "objects[0].catalogue");
    EXPECT_NE(std::string(e.what()).find("mug_"), std::string::npos) << e.what();  // close names
  }
}

SceneSpec clutter_spec(unsigned seed, int count) {
  SceneSpec spec;
  spec.robot.enabled = false;
  spec.clutter.count = count;
  spec.clutter.seed = seed;
  spec.clutter.categories = {"ball", "can", "box"};
  return spec;
}

TEST(SceneBuilder, ClutterIsSeededOnTheTableAndApart) {
  const double spec_margin = ClutterSpec{}.margin;
  const BuiltScene a = build_scene(clutter_spec(5, 6), {});
  const BuiltScene b = build_scene(clutter_spec(5, 6), {});
  const BuiltScene c = build_scene(clutter_spec(6, 6), {});
  EXPECT_EQ(a.document(), b.document());  // same seed, same scene
  EXPECT_NE(a.document(), c.document());
  ASSERT_EQ(a.objects.size(), 6u);
  const auto& catalogue = ObjectCatalogue::builtin();
  for (const PlacedObject& object : a.objects) {
    const std::string category = catalogue.get(object.catalogue_name).category;
    EXPECT_TRUE(category == "ball" || category == "can" || category == "box") << category;
    EXPECT_EQ(object.segmentation_id, scene_ids().room);  // clutter is scenery
  }
  // On the table top, inside the margin, and apart from each other.
  const World world(clutter_spec(5, 6));
  const TableSpec& table = world.spec().table;
  std::vector<Eigen::Vector2d> spots;
  for (const std::string& name : world.object_names()) {
    const Eigen::Vector3d p = world.object_pose(name).position;
    EXPECT_NEAR(p.z(), table.height + 0.001, 1e-9) << name;
    EXPECT_LT((p.head<2>() - table.position).cwiseAbs().maxCoeff(), table.size.maxCoeff() / 2)
        << name;
    EXPECT_LT(std::abs(p.x() - table.position.x()), table.size.x() / 2 - spec_margin) << name;
    EXPECT_LT(std::abs(p.y() - table.position.y()), table.size.y() / 2 - spec_margin) << name;
    for (const Eigen::Vector2d& other : spots)
      EXPECT_GT((other - p.head<2>()).norm(), 0.03) << name;
    spots.push_back(p.head<2>());
  }
  // Too many to fit is an error naming the field.
  try {
    build_scene(clutter_spec(5, 50), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "clutter.count");
  }
}

TEST(SceneBuilder, ClutterWithoutCategoriesIsTheLabsSceneryNeverARecognitionSetsObject) {
  const auto& catalogue = ObjectCatalogue::builtin();
  std::set<std::string> drawn;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SceneSpec spec = clutter_spec(seed, 5);
    spec.clutter.categories.clear();
    for (const PlacedObject& object : build_scene(spec, {}).objects) {
      EXPECT_EQ(catalogue.get(object.catalogue_name).set, kScenerySet) << object.catalogue_name;
      drawn.insert(object.catalogue_name);
    }
  }
  EXPECT_GE(drawn.size(), 6u);  // the pool is the whole set, not one object
  ASSERT_GE(catalogue.in_set(kScenerySet).size(), 8u);
  for (const ObjectSpec* o : catalogue.in_set(kScenerySet)) {
    for (const std::string set : {"categorization", "icubworld1", "icwt"}) {
      const auto categories = catalogue.categories(set);
      EXPECT_EQ(std::find(categories.begin(), categories.end(), o->category), categories.end())
          << o->name << " shares its category with the " << set << " set";
    }
  }
}

TEST(SceneBuilder, VariationIsSeededAndBounded) {
  SceneSpec spec;
  spec.robot.enabled = false;
  spec.objects.push_back({.name = "mug", .catalogue_name = "mug_1", .position = {0.4, 0.0, 0.6}});
  spec.variation = {.seed = 11, .light_intensity = 0.2, .colour = 0.05, .object_position = 0.02};
  const BuiltScene a = build_scene(spec, {});
  const BuiltScene b = build_scene(spec, {});
  EXPECT_EQ(a.document(), b.document());
  const double moved = (a.spec.objects[0].position - spec.objects[0].position).norm();
  EXPECT_GT(moved, 0.0);
  EXPECT_LE(moved, 0.02 * std::sqrt(2.0) + 1e-12);
  const double light = a.spec.lights[0].intensity / spec.lights[0].intensity;
  EXPECT_GE(light, 0.8);
  EXPECT_LE(light, 1.2);
  EXPECT_NE(light, 1.0);
  EXPECT_LE((a.spec.table.surface.colour - spec.table.surface.colour).cwiseAbs().maxCoeff(), 0.05);
  spec.variation.seed = 12;
  EXPECT_NE(build_scene(spec, {}).document(), a.document());
}

}  // namespace
}  // namespace icub::sim
