// Every number of a scene file is checked where it is read: a non-finite or huge value, a
// negative seed, a key given twice, too many objects or too large a file is an error that names
// the file, the line and the key, never a scene that renders black or a step that never ends.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "sim/model/scene_spec.hpp"
#include "support/scene_parse_error.hpp"

namespace icub::sim {
namespace {

std::string parse_error(const std::string& yaml) {
  return icub::testing::scene_parse_error(yaml);
}

// One numeric key of the scene format: a scene with VALUE in its place, and the field an error
// must name.
struct NumericKey {
  std::string yaml;  // "VALUE" stands for the number
  std::string field;
};

// Every numeric key of a scene file (models/scenes/tabletop.yaml documents the format).
const std::vector<NumericKey> kNumericKeys{
    {"timestep: VALUE\n", "timestep"},
    {"table: {position: [VALUE, 0]}\n", "table.position[0]"},
    {"table: {size: [1, VALUE]}\n", "table.size[1]"},
    {"table: {height: VALUE}\n", "table.height"},
    {"table: {thickness: VALUE}\n", "table.thickness"},
    {"table: {surface: {colour: [0, VALUE, 0]}}\n", "table.surface.colour[1]"},
    {"table: {surface: {texture_scale: VALUE}}\n", "table.surface.texture_scale"},
    {"room: {half_extent: VALUE}\n", "room.half_extent"},
    {"room: {wall_height: VALUE}\n", "room.wall_height"},
    {"room: {floor: {texture_scale: VALUE}}\n", "room.floor.texture_scale"},
    {"room: {walls: {colour: [VALUE, 0, 0]}}\n", "room.walls.colour[0]"},
    {"lights:\n  - {position: [0, 0, VALUE]}\n", "lights[0].position[2]"},
    {"lights:\n  - {direction: [0, VALUE, -1]}\n", "lights[0].direction[1]"},
    {"lights:\n  - {intensity: VALUE}\n", "lights[0].intensity"},
    {"lights:\n  - {colour: [1, 1, VALUE]}\n", "lights[0].colour[2]"},
    {"objects:\n  - {catalogue: mug_1, pose: [VALUE, 0]}\n", "objects[0].pose[0]"},
    {"objects:\n  - {catalogue: mug_1, pose: [0.4, 0, VALUE]}\n", "objects[0].pose[2]"},
    {"objects:\n  - {catalogue: mug_1, pose: [0.4, 0, 0.8, VALUE, 0, 0, 0]}\n",
     "objects[0].pose[3]"},
    {"clutter: {count: VALUE}\n", "clutter.count"},
    {"clutter: {seed: VALUE}\n", "clutter.seed"},
    {"clutter: {margin: VALUE}\n", "clutter.margin"},
    {"robot: {camera: {width: VALUE}}\n", "robot.camera.width"},
    {"robot: {camera: {height: VALUE}}\n", "robot.camera.height"},
    {"robot: {camera: {fx: VALUE}}\n", "robot.camera.fx"},
    {"robot: {joints: {neck_pitch: VALUE}}\n", "robot.joints.neck_pitch"},
    {"robot: {look_at: [0.4, VALUE, 0.7]}\n", "robot.look_at[1]"},
    {"variation: {seed: VALUE}\n", "variation.seed"},
    {"variation: {light_intensity: VALUE}\n", "variation.light_intensity"},
    {"variation: {colour: VALUE}\n", "variation.colour"},
    {"variation: {object_position: VALUE}\n", "variation.object_position"},
    {"variation: {object_yaw: VALUE}\n", "variation.object_yaw"},
};

std::string with_value(const std::string& yaml, const std::string& value) {
  std::string text = yaml;
  text.replace(text.find("VALUE"), 5, value);
  return text;
}

TEST(SceneSpecNumbers, EveryNumericKeyRefusesNonFiniteAndHugeValues) {
  for (const NumericKey& key : kNumericKeys) {
    // The key accepts some ordinary value (so the refusals below are about the value).
    bool accepted = false;
    for (const char* ordinary : {"0", "1", "0.5", "320", "0.002"})
      accepted = accepted || parse_error(with_value(key.yaml, ordinary)).empty();
    EXPECT_TRUE(accepted) << key.field << " accepts no ordinary value";
    for (const char* hostile : {".nan", ".inf", "-.inf", "1e300", "-1e300", "1e-300x"}) {
      const std::string error = parse_error(with_value(key.yaml, hostile));
      SCOPED_TRACE(key.field + " = " + hostile + " → " + error);
      EXPECT_EQ(error.rfind("scene.yaml:", 0), 0u);
      EXPECT_NE(error.find(": " + key.field + ": "), std::string::npos);
      EXPECT_NE(error.find(hostile), std::string::npos);  // the message quotes the bad value
    }
  }
}

TEST(SceneSpecNumbers, MessagesStateTheAcceptedRange) {
  EXPECT_EQ(parse_error("timestep: 1e-300\n"),
            "scene.yaml:1: timestep: must lie in [1e-05, 0.05], got 1e-300");
  EXPECT_EQ(parse_error("table:\n  height: .nan\n"),
            "scene.yaml:2: table.height: expected a finite number, got '.nan'");
  EXPECT_EQ(parse_error("objects:\n  - {catalogue: mug_1, pose: [0.4, 1e6]}\n"),
            "scene.yaml:2: objects[0].pose[1]: must lie in [-50, 50], got 1e6");
  EXPECT_EQ(parse_error("clutter: {count: 51}\n"),
            "scene.yaml:1: clutter.count: must lie in [0, 50], got 51");
}

TEST(SceneSpecNumbers, SeedsAreWholeAndNonNegative) {
  EXPECT_EQ(
      parse_error("variation: {seed: -1}\n"),
      "scene.yaml:1: variation.seed: expected a seed: an integer in [0, 4294967295], got '-1'");
  EXPECT_NE(parse_error("clutter: {seed: 4294967296}\n").find("expected a seed"),
            std::string::npos);
  EXPECT_NE(parse_error("clutter: {seed: 1.5}\n").find("expected a seed"), std::string::npos);
  EXPECT_EQ(parse_scene_spec("variation: {seed: 4294967295}\n", "s.yaml").variation.seed,
            4294967295u);
}

TEST(SceneSpecNumbers, AKeyGivenTwiceIsAnError) {
  EXPECT_EQ(parse_error("table:\n  height: 0.6\n  height: 0.7\n"),
            "scene.yaml:3: table.height: the key is given twice");
  EXPECT_EQ(parse_error("timestep: 0.002\ntimestep: 0.001\n"),
            "scene.yaml:2: timestep: the key is given twice");
}

TEST(SceneSpecNumbers, ObjectCountIsLimited) {
  std::string yaml = "objects:\n";
  for (std::size_t i = 0; i <= kMaxSceneObjects; ++i)
    yaml += "  - {catalogue: mug_1, name: m" + std::to_string(i) + ", pose: [0.4, 0]}\n";
  EXPECT_EQ(parse_error(yaml), "scene.yaml:2: objects: at most " +
                                   std::to_string(kMaxSceneObjects) + " objects, got " +
                                   std::to_string(kMaxSceneObjects + 1));
}

TEST(SceneSpecNumbers, AFileLargerThanTheLimitIsRefusedBeforeReading) {
  const auto path = std::filesystem::temp_directory_path() / "icub_twin_huge_scene.yaml";
  {
    std::ofstream out(path);
    out << "name: huge\n# " << std::string(2u << 20, 'x') << "\n";
  }
  try {
    load_scene_spec(path.string());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), path.string());
    EXPECT_NE(e.message().find("at most 1048576 are read"), std::string::npos) << e.message();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace icub::sim
