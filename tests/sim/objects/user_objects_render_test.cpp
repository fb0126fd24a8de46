// User objects in a scene: a textured OBJ and a coloured STL the test writes, installed with
// use_user_objects and named by `catalogue:` in a scene YAML, compile in MuJoCo, come to rest on
// the table with their bottom on it, and render with their own segmentation ids and colours
// (the PNG texture's red, the STL's blue).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/objects/user_objects.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"
#include "support/user_object_files.hpp"

namespace icub::sim {
namespace {

namespace fs = std::filesystem;
using icub::testing::write_text;

TEST(UserObjectsInAScene, RestOnTheTableAndRenderWithTheirIdsAndColours) {
  const fs::path dir =
      fs::temp_directory_path() / ("user_objects_scene_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_text(dir / "crate.obj", icub::testing::box_obj({10, 5, -30}, {80, 120, 60}));
  icub::testing::write_png(dir / "crate.png", {20, 20, 230});  // BGR: red
  write_text(dir / "crate.yaml",
             "mesh: crate.obj\ntexture: crate.png\ncategory: crate\nmass: 0.3\nscale: 0.001\n"
             "up_axis: +y\n");
  write_text(dir / "block.stl", icub::testing::binary_stl(
                                    icub::testing::box_triangles({0, 0, 0}, {0.06, 0.06, 0.08})));
  write_text(dir / "block.yaml",
             "mesh: block.stl\ncategory: block\nmass: 0.2\ncolour: \"#1030e0\"\nid: 4321\n");

  const std::string scene_yaml =
      "robot: {enabled: false}\n"
      "objects:\n"
      "  - {catalogue: crate, pose: [0.40, 0.08]}\n"
      "  - {catalogue: block, pose: [0.40, -0.08]}\n";
  // Unknown until installed; then usable like any catalogue object.
  EXPECT_THROW(World(parse_scene_spec(scene_yaml, "scene.yaml")), Error);
  use_user_objects(dir.string());
  use_user_objects(dir.string());  // again: nothing changes
  const ObjectSpec& crate = ObjectCatalogue::builtin().get("crate");
  EXPECT_EQ(crate.id, 1001);  // 1000 + its place after block.yaml
  EXPECT_EQ(ObjectCatalogue::builtin().get("block").id, 4321);
  EXPECT_TRUE(ObjectCatalogue::builtin().contains("mug_1"));

  World world(parse_scene_spec(scene_yaml, "scene.yaml"));
  const double table_top = world.spec().table.height;
  world.step_for(1.0);
  for (const char* name : {"crate", "block"}) {
    SCOPED_TRACE(name);
    const Pose pose = world.object_pose(name);
    EXPECT_NEAR(pose.position.z(), table_top + 0.001, 0.003);  // resting on its feet
    EXPECT_GT(std::abs(pose.rotation.w()), 0.999);             // upright
  }

  CameraRenderer renderer(world);
  const CameraImage image = renderer.render(
      LookAtCamera{.position = {0.0, 0.0, 1.0}, .target = {0.40, 0.0, table_top + 0.05}},
      {.width = 320, .height = 240, .segmentation = true});
  for (const auto& [id, red] : {std::pair{1001, true}, std::pair{4321, false}}) {
    SCOPED_TRACE(id);
    const cv::Mat mask = image.segmentation == id;
    ASSERT_GT(cv::countNonZero(mask), 300);
    const cv::Scalar mean = cv::mean(image.rgb, mask);  // B, G, R
    if (red)
      EXPECT_GT(mean[2], mean[0] + 60);
    else
      EXPECT_GT(mean[0], mean[2] + 60);
  }
  cv::imwrite("user_objects_scene.png", image.rgb);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace icub::sim
