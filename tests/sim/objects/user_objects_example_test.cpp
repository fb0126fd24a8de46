// The example of docs/objects.md#your-own-objects: examples/objects/make_example_objects.py
// writes a folder (a textured y-up OBJ vase in millimetres, a z-up ASCII STL block in metres)
// that loads as two user objects of the documented sizes, upright, bottom centre at the origin.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "sim/objects/user_objects.hpp"

namespace icub::sim {
namespace {
namespace fs = std::filesystem;

TEST(UserObjectsExample, TheDocumentedFolderLoads) {
  const fs::path dir =
      fs::temp_directory_path() / ("user_objects_example_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string command = "/usr/bin/python3 " ICUB_TWIN_SOURCE_DIR
                              "/examples/objects/make_example_objects.py " +
                              dir.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::vector<ObjectSpec> objects = read_user_objects(dir.string());
  ASSERT_EQ(objects.size(), 2u);
  const ObjectSpec& block = objects[0];  // hex_block.yaml sorts first
  const ObjectSpec& vase = objects[1];
  EXPECT_EQ(block.name, "hex_block");
  EXPECT_EQ(block.id, 1100);
  EXPECT_NEAR(block.size.x(), 0.08, 1e-6);
  EXPECT_NEAR(block.size.z(), 0.05, 1e-6);
  EXPECT_TRUE(block.user_mesh->texture_png.empty());
  EXPECT_EQ(vase.name, "vase");
  EXPECT_EQ(vase.id, 1001);
  EXPECT_EQ(vase.category, "vase");
  EXPECT_NEAR(vase.size.z(), 0.160, 1e-6);  // 160 mm tall along the mesh's y
  EXPECT_NEAR(vase.size.x(), 0.092, 1e-3);  // 2 × 46 mm at the widest ring
  EXPECT_FALSE(vase.user_mesh->texture_png.empty());
  for (const ObjectSpec* o : {&block, &vase}) {
    SCOPED_TRACE(o->name);
    const Mesh& m = o->user_mesh->mesh;
    EXPECT_NEAR(bounds_min(m).z(), 0.0, 1e-12);
    EXPECT_NEAR(bounds_min(m).x() + bounds_max(m).x(), 0.0, 1e-6);
    EXPECT_NEAR(bounds_min(m).y() + bounds_max(m).y(), 0.0, 1e-6);
    EXPECT_GT(volume(m), 0.0);
    EXPECT_EQ(open_edge_count(m, 1e-7), 0);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace icub::sim
