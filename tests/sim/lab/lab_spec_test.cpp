// The scene's `lab:` section and `people:` list: every field read, errors naming the file, the
// line and the field, unknown and misplaced keys refused, the checks of props and people.
#include "sim/lab/lab_spec.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "sim/model/scene_spec.hpp"
#include "support/scene_parse_error.hpp"

namespace icub::sim {
namespace {

std::string parse_error(const std::string& yaml) {
  return icub::testing::scene_parse_error(yaml);
}

TEST(LabSpec, ReadsEveryField) {
  const SceneSpec spec = parse_scene_spec(R"(
room: {half_extent: 4.5, wall_height: 2.8}
lab:
  photos: pictures
  props:
    - {kind: desk, name: d, position: [2.5, 1.0], yaw: 3.0, size: [0.6, 1.2, 0.7], seed: 4}
    - {kind: monitor, position: [2.6, 1.0, 0.7], on: false, screen: plot}
    - {kind: shelf, position: [3.9, -2.0], objects: [mug_1, box_1]}
    - {kind: poster, wall: left, at: 1.5, height: 1.6, size: [0.5, 0.7], photo: 2}
    - {kind: window, wall: front, at: 2.0, intensity: 0.3, light_direction: [-1, 0, -0.5],
       light_colour: [1, 0.9, 0.8]}
    - {kind: ceiling_light, position: [1.5, 0.5], on: false, intensity: 0.2}
people:
  - {name: ann, position: [2.0, 0.5], facing: 3.0, walk_to: [3.0, -0.5], speed: 0.6,
     look_seed: 9}
  - {position: [3.0, 1.0]}
)",
                                          "/data/scenes/lab.yaml");
  EXPECT_EQ(spec.lab.photos, "/data/scenes/pictures");
  ASSERT_EQ(spec.lab.props.size(), 6u);
  const LabProp& desk = spec.lab.props[0];
  EXPECT_EQ(desk.kind, LabPropKind::desk);
  EXPECT_EQ(desk.name, "d");
  EXPECT_EQ(desk.position, Eigen::Vector2d(2.5, 1.0));
  EXPECT_DOUBLE_EQ(*desk.yaw, 3.0);
  EXPECT_EQ(desk.size, (std::vector<double>{0.6, 1.2, 0.7}));
  EXPECT_EQ(desk.seed, 4u);
  const LabProp& monitor = spec.lab.props[1];
  EXPECT_EQ(monitor.name, "monitor_1");  // kind and index when unnamed
  EXPECT_DOUBLE_EQ(*monitor.elevation, 0.7);
  EXPECT_FALSE(monitor.on);
  EXPECT_EQ(*monitor.screen, LabScreen::plot);
  EXPECT_FALSE(monitor.yaw.has_value());
  EXPECT_EQ(spec.lab.props[2].objects, (std::vector<std::string>{"mug_1", "box_1"}));
  const LabProp& poster = spec.lab.props[3];
  EXPECT_EQ(poster.wall, LabWall::left);
  EXPECT_DOUBLE_EQ(poster.at, 1.5);
  EXPECT_DOUBLE_EQ(*poster.height, 1.6);
  EXPECT_EQ(poster.photo, 2);
  const LabProp& window = spec.lab.props[4];
  EXPECT_DOUBLE_EQ(window.intensity, 0.3);
  EXPECT_EQ(*window.light_direction, Eigen::Vector3d(-1, 0, -0.5));
  EXPECT_EQ(window.light_colour, Eigen::Vector3d(1, 0.9, 0.8));
  EXPECT_FALSE(spec.lab.props[5].on);
  EXPECT_EQ(lab_light_count(spec.lab), 1u);  // the window; the ceiling light is off

  ASSERT_EQ(spec.people.size(), 2u);
  EXPECT_EQ(spec.people[0].name, "ann");
  EXPECT_EQ(spec.people[0].position, Eigen::Vector2d(2.0, 0.5));
  EXPECT_DOUBLE_EQ(spec.people[0].facing, 3.0);
  EXPECT_EQ(*spec.people[0].walk_to, Eigen::Vector2d(3.0, -0.5));
  EXPECT_DOUBLE_EQ(spec.people[0].speed, 0.6);
  EXPECT_EQ(spec.people[0].look_seed, 9u);
  EXPECT_EQ(spec.people[1].name, "person_1");
  EXPECT_FALSE(spec.people[1].walk_to.has_value());
}

TEST(LabSpec, ErrorsNameFileLineAndField) {
  const std::string room = "room: {half_extent: 4.5}\n";
  EXPECT_EQ(parse_error(room + "lab:\n  props:\n    - {kind: sofa}\n"),
            "scene.yaml:4: lab.props[0].kind: unknown lab prop kind 'sofa' (expected desk, "
            "monitor, chair, shelf, cabinet, poster, window, door, whiteboard or ceiling_light)");
  EXPECT_EQ(parse_error(room + "lab:\n  props:\n    - {position: [2, 2]}\n"),
            "scene.yaml:4: lab.props[0].kind: missing (desk, monitor, chair, shelf, cabinet, "
            "poster, window, door, whiteboard or ceiling_light)");
  EXPECT_EQ(parse_error(room + "lab:\n  props:\n    - {kind: desk, colour: red}\n"),
            "scene.yaml:4: lab.props[0].colour: unknown key (typo?)");
  EXPECT_EQ(
      parse_error(room + "lab:\n  props:\n    - {kind: desk, position: [2, 2], wall: front}\n"),
      "scene.yaml:4: lab.props[0].wall: not a key of a desk");
  EXPECT_EQ(
      parse_error(room + "lab:\n  props:\n    - {kind: chair, position: [2, 2], screen: code}\n"),
      "scene.yaml:4: lab.props[0].screen: only monitors have a screen");
  EXPECT_EQ(parse_error(room + "lab:\n  props:\n    - {kind: poster, size: [1, 2, 3]}\n"),
            "scene.yaml:4: lab.props[0].size: expected 2 numbers");
  EXPECT_EQ(parse_error(room + "lab:\n  props:\n    - {kind: desk, position: [2, 2], seed: -1}\n"),
            "scene.yaml:4: lab.props[0].seed: expected a seed: an integer in [0, 4294967295], "
            "got '-1'");
  EXPECT_EQ(parse_error(room + "lab:\n  lamps: []\n"),
            "scene.yaml:3: lab.lamps: unknown key (typo?)");
  // Checks made as each prop is read carry its line.
  EXPECT_EQ(parse_error(room + "lab:\n  props:\n    - {kind: desk, position: [2, 2]}\n"
                               "    - {kind: chair, position: [0.8, 0.3]}\n"),
            "scene.yaml:5: lab.props[1].position: floor props keep 1 m clear of the robot (the "
            "shown object must stay the nearest)");
  EXPECT_NE(parse_error(room + "lab:\n  props:\n    - {kind: shelf, position: [4.4, 0]}\n")
                .find("scene.yaml:4: lab.props[0].position: the prop must stand inside the room"),
            std::string::npos);
  EXPECT_NE(parse_error(room + "lab:\n  props:\n    - {kind: poster, wall: back, at: 4.3}\n")
                .find("scene.yaml:4: lab.props[0].at: the prop must lie on the wall"),
            std::string::npos);
  EXPECT_NE(parse_error(room + "lab:\n  props:\n    - {kind: poster, height: 2.4}\n")
                .find("scene.yaml:4: lab.props[0].height:"),
            std::string::npos);
  EXPECT_EQ(parse_error(room + "lab:\n  props:\n    - {kind: desk, name: a, position: [2, 2]}\n"
                               "    - {kind: desk, name: a, position: [2, -2]}\n"),
            "scene.yaml:5: lab.props[1].name: prop name 'a' is used twice");
  EXPECT_EQ(
      parse_error(room + "lab:\n  props:\n    - {kind: desk, name: 'a b', position: [2, 2]}\n"),
      "scene.yaml:4: lab.props[0].name: must be 1-64 letters, digits, '_' or '-', got 'a b'");
  EXPECT_EQ(parse_error(room + "lab:\n  props:\n    - {kind: cabinet, position: [2, 2], "
                               "objects: [mug_1]}\n"),
            "scene.yaml:4: lab.props[0].objects: only shelves hold objects");
  EXPECT_EQ(parse_error(room + "lab:\n  photos: ''\n"),
            "scene.yaml:3: lab.photos: must not be empty");
}

TEST(LabSpec, TooManyLightsAreRefused) {
  std::string yaml = "room: {half_extent: 4.5}\nlab:\n  props:\n";
  for (int i = 0; i < 6; ++i)
    yaml += "    - {kind: ceiling_light, position: [" + std::to_string(1.0 + 0.5 * i) + ", 0]}\n";
  // The scene's default light plus six panels: seven, one too many.
  EXPECT_NE(parse_error(yaml).find("scene.yaml: lights: at most 6 lights"), std::string::npos)
      << parse_error(yaml);
}

TEST(PeopleSpec, ChecksNamesDistanceSpeedAndRoom) {
  const std::string room = "room: {half_extent: 4.5}\n";
  EXPECT_EQ(parse_error(room + "people:\n  - {name: a, position: [2, 0]}\n  - {name: a, position: "
                               "[3, 0]}\n"),
            "scene.yaml:4: people[1].name: person name 'a' is used twice");
  EXPECT_EQ(parse_error(room + "people:\n  - {position: [0.5, 0.5]}\n"),
            "scene.yaml:3: people[0].position: must stand 1 to 4.5 m from the robot, got "
            "0.707107 m");
  EXPECT_EQ(parse_error(room + "people:\n  - {position: [4.0, 3.0]}\n"),
            "scene.yaml:3: people[0].position: must stand 1 to 4.5 m from the robot, got "
            "5.000000 m");
  EXPECT_NE(parse_error("people:\n  - {position: [3.0, 0]}\n")  // the default room: walls at 2.5
                .find("scene.yaml:2: people[0].position: must stand inside the room"),
            std::string::npos);
  EXPECT_EQ(parse_error(room + "people:\n  - {position: [2, 0], speed: 0}\n"),
            "scene.yaml:3: people[0].speed: must lie in (0, 3], got 0");
  EXPECT_EQ(parse_error(room + "people:\n  - {position: [2, 1], walk_to: [2, -1], speed: -1}\n"),
            "scene.yaml:3: people[0].speed: must lie in (0, 3], got -1");
  // A walk past the robot comes too near, though both ends are far enough.
  EXPECT_EQ(parse_error(room + "people:\n  - {position: [0.5, 2], walk_to: [0.5, -2]}\n"),
            "scene.yaml:3: people[0].walk_to: the walk must stay 1 to 4.5 m from the robot");
  EXPECT_NE(parse_error(room + "people:\n  - {position: [2, 0], walk_to: [2, 4.4]}\n")
                .find("scene.yaml:3: people[0].walk_to: must lie inside the room"),
            std::string::npos);
  EXPECT_EQ(parse_error(room + "people:\n  - {position: [2, 0], hat: true}\n"),
            "scene.yaml:3: people[0].hat: unknown key (typo?)");
  EXPECT_EQ(parse_error(room + "people:\n  - {position: [2, 0, 0]}\n"),
            "scene.yaml:3: people[0].position: expected 2 numbers");
  EXPECT_EQ(parse_error(room + "people: {a: 1}\n"),
            "scene.yaml:2: people: expected a list of people");
}

TEST(PeopleSpec, CheckOfASpecBuiltInCode) {
  SceneSpec spec;
  spec.room.half_extent = 4.5;
  spec.people.push_back({.name = "p", .position = {2.0, 0.0}});
  EXPECT_NO_THROW(spec.check());
  spec.people[0].speed = 0.0;
  try {
    spec.check();
    FAIL() << "a speed of 0 passed";
  } catch (const Error& e) {
    EXPECT_EQ(*e.field(), "people[0].speed");
  }
}

TEST(LabScene, ParsesAndKeepsTheTable) {
  const SceneSpec lab = load_scene_spec(lab_scene_path());
  const SceneSpec tabletop = load_scene_spec(default_scene_path());
  EXPECT_GE(lab.lab.props.size(), 15u);
  EXPECT_GE(lab.people.size(), 2u);
  EXPECT_LE(lab.people.size(), 3u);
  bool walking = false;
  for (const PersonSpec& person : lab.people) {
    EXPECT_GE(person.position.norm(), 1.5) << person.name;
    EXPECT_LE(person.position.norm(), 4.0) << person.name;
    walking = walking || person.walk_to.has_value();
  }
  EXPECT_TRUE(walking);
  // The table and its objects as in the table-top scene, so the presets' sessions see them alike.
  EXPECT_EQ(lab.table.position, tabletop.table.position);
  EXPECT_DOUBLE_EQ(lab.table.height, tabletop.table.height);
  ASSERT_EQ(lab.objects.size(), tabletop.objects.size());
  for (std::size_t i = 0; i < lab.objects.size(); ++i)
    EXPECT_EQ(lab.objects[i].catalogue_name, tabletop.objects[i].catalogue_name);
}

}  // namespace
}  // namespace icub::sim
