// The documented user-object commands (docs/objects.md#your-own-objects) on the folder that
// examples/objects/make_example_objects.py writes: `objects --objects` lists them with their
// ids, `render --objects` draws the example scene with their segmentation ids, `generate
// --objects --categories` plans a dataset of them, and a category they lack is a usage error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using icub::testing::run_command;

TEST(UserObjectsCommands, ListRenderAndPlanTheExampleFolder) {
  const fs::path dir =
      fs::temp_directory_path() / ("user_objects_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string objects = (dir / "my_objects").string();
  const std::string cli = ICUB_TWIN_CLI;
  ASSERT_EQ(run_command("/usr/bin/python3 " ICUB_TWIN_SOURCE_DIR
                        "/examples/objects/make_example_objects.py " +
                        objects)
                .exit_code,
            0);

  const auto listed = run_command(cli + " objects --objects " + objects + " --set user --json");
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_NE(listed.out.find("\"id\":1001,\"instance\":1,\"mass\":0.35,\"name\":\"vase\""),
            std::string::npos)
      << listed.out;
  EXPECT_NE(listed.out.find("\"name\":\"hex_block\""), std::string::npos);

  const auto rendered =
      run_command(cli + " render --objects " + objects +
                  " --scene " ICUB_TWIN_SOURCE_DIR
                  "/examples/objects/user_objects_scene.yaml --width 240 --height 180 "
                  "--out " +
                  (dir / "frame.png").string() + " --segmentation " + (dir / "ids.png").string());
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  EXPECT_NE(rendered.out.find("1001 vase ("), std::string::npos) << rendered.out;
  EXPECT_NE(rendered.out.find("1100 hex_block ("), std::string::npos) << rendered.out;
  EXPECT_TRUE(fs::exists(dir / "frame.png"));
  // Without the folder the scene's names are unknown.
  EXPECT_EQ(run_command(cli +
                        " render --scene " ICUB_TWIN_SOURCE_DIR
                        "/examples/objects/user_objects_scene.yaml --out " +
                        (dir / "no.png").string())
                .exit_code,
            1);

  const std::string generate = cli + " generate --preset hello-icubworld --dry-run --out " +
                               (dir / "ds").string() + " --objects " + objects;
  const auto planned = run_command(generate + " --categories vase,block");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  EXPECT_NE(planned.out.find("8 sequences"), std::string::npos) << planned.out;
  EXPECT_NE(planned.out.find("robot/test/hex_block"), std::string::npos) << planned.out;
  const auto unknown = run_command(generate + " --categories vases");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(
      unknown.err.find("--categories: 'vases' is not a category of the user objects (block, vase)"),
      std::string::npos)
      << unknown.err;
  fs::remove_all(dir);
}

}  // namespace
