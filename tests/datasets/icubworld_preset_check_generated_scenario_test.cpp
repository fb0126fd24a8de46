// `icub-twin generate --preset hello-icubworld` and `--preset categorization` with the real twin
// (a few 64×48 frames per sequence), then `icub-twin dataset check` on what they wrote: both
// trees follow their layout rule by rule (docs/datasets.md#the-other-presets-trees), robot-mode
// lines included.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "support/run_command.hpp"

namespace {
namespace fs = std::filesystem;
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class GeneratedPresetTree : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("icub-preset-generated-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Generates `preset` into root_/tree and checks it: exit 0, and what was read.
  void generate_and_check(const std::string& preset, int frames, const std::string& counts,
                          const std::string& more_flags = "") {
    const fs::path tree = root_ / "tree";
    const auto generated = run_command(cli + " generate --preset " + preset + " --out " +
                                       tree.string() + " --frames " + std::to_string(frames) +
                                       " --resolution 64x48 --jobs 2" + more_flags);
    ASSERT_EQ(generated.exit_code, 0) << generated.out << generated.err;
    const auto checked = run_command(cli + " dataset check " + tree.string());
    EXPECT_EQ(checked.exit_code, 0) << checked.out << checked.err;
    EXPECT_TRUE(contains(
        checked.out, "checked " + tree.string() + " as " + preset + ": frames, crops; " + counts))
        << checked.out;
  }

  fs::path root_;
};

TEST_F(GeneratedPresetTree, HelloIcubworldPassesTheCheck) {
  // 7 objects × 2 modes × 2 splits, 3 frames each.
  generate_and_check("hello-icubworld", 3, "7 objects, 28 frame folders, 84 frames, 84 lines");
}

TEST_F(GeneratedPresetTree, CategorizationPassesTheCheck) {
  // 10 categories × (4 sets × 3 instances + the categorization set's new one), 2 frames each.
  generate_and_check("categorization", 2, "40 objects, 130 frame folders, 260 frames, 260 lines");
}

TEST_F(GeneratedPresetTree, CategorizationOfTwoSetsPassesTheCheck) {
  // 10 categories × (3 training instances + the new one), 2 frames each.
  generate_and_check("categorization", 2, "40 objects, 40 frame folders, 80 frames, 80 lines",
                     " --sets categorization,train");
  EXPECT_FALSE(fs::exists(root_ / "tree/frames/robot"));
  EXPECT_FALSE(fs::exists(root_ / "tree/crops/demonstrator"));
}

}  // namespace
