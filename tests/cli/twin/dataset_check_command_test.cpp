// `icub-twin dataset check DIR` on the small valid iCWT tree of support/icubworld_release_tree.hpp:
// exit 0 with --any-length, 1 with the frame-count rule or a broken line (printed as
// `path:line: [rule] message`), the JSON report, and exit 2 for a DIR that is not a folder, a
// report that would be written inside it or an unknown --format; and on the hello-icubworld and
// categorization trees of support/icubworld_preset_tree.hpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/icubworld_preset_tree.hpp"
#include "support/icubworld_release_tree.hpp"
#include "support/run_command.hpp"

namespace {
namespace fs = std::filesystem;
using icub::testing::PresetTree;
using icub::testing::ReleaseTree;
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(DatasetCheckCommand, ExitCodesAndThePrintedDeviations) {
  const fs::path root =
      fs::temp_directory_path() / ("icub-dataset-check-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const ReleaseTree tree(root / "iCWT");
  tree.write();
  const std::string check = cli + " dataset check " + tree.root().string();

  const auto sound = run_command(check + " --any-length");
  EXPECT_EQ(sound.exit_code, 0) << sound.out << sound.err;
  EXPECT_TRUE(contains(sound.out,
                       "part3, part3_cropped, Images, Annotations, ImageSets (1 part, 1 "
                       "cropped part); 4 "
                       "objects, 11 frame folders, 29 frames, 33 lines read; 1 "
                       "annotation, 1 image-set id"))
      << sound.out;
  EXPECT_TRUE(contains(sound.out, "no deviations from the released iCubWorld Transformations"))
      << sound.out;

  // Three frames a folder: short of the released 100.
  const fs::path json = root / "check.json";
  const auto short_folders = run_command(check + " --max-report 2 --json " + json.string());
  EXPECT_EQ(short_folders.exit_code, 1) << short_folders.err;
  EXPECT_TRUE(contains(short_folders.out,
                       "part3/mug/mug1/ROT2D/day3/left: [frame.count] 3 frames: a released "
                       "folder holds 100..499"))
      << short_folders.out;
  EXPECT_TRUE(contains(short_folders.out, "... 9 more deviations not listed")) << short_folders.out;
  EXPECT_TRUE(
      contains(short_folders.out, "deviations by rule:\n  frame.count                  11\n"))
      << short_folders.out;
  EXPECT_TRUE(contains(short_folders.err, "11 deviations from the released iCubWorld"))
      << short_folders.err;
  const nlohmann::json report = nlohmann::json::parse(ReleaseTree::read_text(json));
  EXPECT_EQ(report["ok"], false);
  EXPECT_EQ(report["deviation_count"], 11);
  EXPECT_EQ(report["count_by_rule"]["frame.count"], 11);
  ASSERT_EQ(report["deviations"].size(), 2u);
  EXPECT_EQ(report["deviations"][0]["rule"], "frame.count");
  EXPECT_EQ(report["deviations"][0]["path"], "part3/mug/mug1/ROT2D/day3/left");
  EXPECT_EQ(report["counts"]["frames"], 29);

  // An odd coordinate on line 2 of an img_info.txt: the path:line: form.
  const fs::path info = tree.eye("ROT2D", 3, "left") / "img_info.txt";
  const double t = ReleaseTree::image_time(ReleaseTree::base("ROT2D", 3) + 1, false);
  ReleaseTree::replace_line(info, 2,
                            ReleaseTree::frame_name(ReleaseTree::base("ROT2D", 3) + 1) + " " +
                                ReleaseTree::stamp(t) + " " + ReleaseTree::stamp(t) +
                                " 320 240 1200 281 200 80 80");
  const auto odd = run_command(check + " --any-length");
  EXPECT_EQ(odd.exit_code, 1);
  EXPECT_TRUE(contains(odd.out,
                       "part3/mug/mug1/ROT2D/day3/left/img_info.txt:2: [img_info.odd] "
                       "bb_tlx 281 odd"))
      << odd.out;

  // Usage errors: no such folder, a file, a report inside the tree.
  EXPECT_EQ(run_command(cli + " dataset check " + (root / "nowhere").string()).exit_code, 2);
  EXPECT_EQ(run_command(cli + " dataset check " + info.string()).exit_code, 2);
  const auto inside = run_command(check + " --json " + (tree.root() / "check.json").string());
  EXPECT_EQ(inside.exit_code, 2);
  EXPECT_TRUE(contains(inside.err, "--json")) << inside.err;
  EXPECT_FALSE(fs::exists(tree.root() / "check.json"));

  // Not a tree at all: of no format, or not of the one asked for.
  const std::string images_sets = cli + " dataset check " + (tree.root() / "ImageSets").string();
  const auto empty = run_command(images_sets);
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_TRUE(contains(empty.out, ".: [tree.not_icubworld] not an iCubWorld tree")) << empty.out;
  EXPECT_TRUE(contains(empty.err, "1 deviation from every iCubWorld tree format")) << empty.err;
  const auto not_icwt = run_command(images_sets + " --format icwt");
  EXPECT_EQ(not_icwt.exit_code, 1);
  EXPECT_TRUE(contains(not_icwt.out, ".: [tree.not_icwt] not an iCubWorld Transformations tree"))
      << not_icwt.out;
  const auto unknown = run_command(images_sets + " --format icubworld28");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(contains(unknown.err, "--format")) << unknown.err;
  fs::remove_all(root);
}

TEST(DatasetCheckCommand, TheOtherPresetsTrees) {
  const fs::path root =
      fs::temp_directory_path() / ("icub-dataset-check-presets-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const PresetTree hello(root / "hello", PresetTree::Kind::hello);
  hello.write();
  const PresetTree categorization(root / "categorization", PresetTree::Kind::categorization);
  categorization.write();

  const fs::path json = root / "check.json";
  const auto sound =
      run_command(cli + " dataset check " + hello.root().string() + " --json " + json.string());
  EXPECT_EQ(sound.exit_code, 0) << sound.out << sound.err;
  EXPECT_TRUE(contains(sound.out,
                       "as hello-icubworld: frames, crops; 2 objects, 8 frame "
                       "folders, 24 frames, 24 lines, 16 crops read\n"))
      << sound.out;
  EXPECT_TRUE(contains(sound.out, "no deviations from the hello-icubworld (iCubWorld 1.0) tree"))
      << sound.out;
  const nlohmann::json report = nlohmann::json::parse(ReleaseTree::read_text(json));
  EXPECT_EQ(report["format"], "hello-icubworld");
  EXPECT_EQ(report["ok"], true);
  EXPECT_EQ(report["counts"]["crops"], 16);

  const auto other = run_command(cli + " dataset check " + categorization.root().string() +
                                 " --format categorization");
  EXPECT_EQ(other.exit_code, 0) << other.out << other.err;
  EXPECT_TRUE(contains(other.out,
                       "no deviations from the categorization (iCubWorld "
                       "Categorization) tree format"))
      << other.out;

  // A robot-mode line with a blob's pixel count.
  const fs::path info = hello.frames("robot", "test", "pig") / "img_info.txt";
  ReleaseTree::replace_line(
      info, 2, PresetTree::frame_name(1) + " " + PresetTree::stamps(1) + " 32 24 250 16 8 32 32");
  const auto robot = run_command(cli + " dataset check " + hello.root().string());
  EXPECT_EQ(robot.exit_code, 1);
  EXPECT_TRUE(
      contains(robot.out, "frames/robot/test/pig/img_info.txt:2: [img_info.robot_box] bbpxN 250"))
      << robot.out;
  EXPECT_TRUE(contains(robot.err, "1 deviation from the hello-icubworld (iCubWorld 1.0) tree"))
      << robot.err;
  fs::remove_all(root);
}

}  // namespace
