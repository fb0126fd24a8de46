// The checker of the twin's hello-icubworld and categorization trees: a small valid tree of each
// (support/icubworld_preset_tree.hpp) has no deviation; each broken copy is reported with the
// exact rule and the file (and line) at fault; the format is told from generator.json or from
// the folders; a tree of no known format is one deviation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "datasets/icubworld_release_check.hpp"
#include "support/icubworld_check_test.hpp"
#include "support/icubworld_preset_tree.hpp"
#include "support/icubworld_release_tree.hpp"

namespace icub::datasets {
namespace {
namespace fs = std::filesystem;
using icub::testing::has;
using icub::testing::listing;
using icub::testing::only;
using icub::testing::PresetTree;
using icub::testing::ReleaseTree;

// The message of the first deviation, which the test expects to contain `part`.
::testing::AssertionResult says(const ReleaseCheckReport& report, const std::string& part) {
  if (!report.deviations.empty() &&
      report.deviations.front().message.find(part) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no '" << part << "' in\n" << listing(report);
}

class PresetCheckTest : public icub::testing::TreeCheckTest<PresetTree> {
 protected:
  explicit PresetCheckTest(PresetTree::Kind kind) : TreeCheckTest("preset-check", kind) {}
  ReleaseCheckReport check(ReleaseFormat format = ReleaseFormat::automatic) const {
    ReleaseCheckOptions options;
    options.format = format;
    return check_icubworld_release(root_, options);
  }
};

class HelloCheck : public PresetCheckTest {
 protected:
  HelloCheck() : PresetCheckTest(PresetTree::Kind::hello) {}
  fs::path info(const std::string& mode = "human", const std::string& split = "train") const {
    return tree_.frames(mode, split, "bottle") / "img_info.txt";
  }
};

class CategorizationCheck : public PresetCheckTest {
 protected:
  CategorizationCheck() : PresetCheckTest(PresetTree::Kind::categorization) {}
};

TEST_F(HelloCheck, TheSmallValidTreeHasNoDeviation) {
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(report.ok()) << listing(report);
  EXPECT_EQ(report.format, ReleaseFormat::hello_icubworld);
  EXPECT_EQ(report.top_folders, (std::vector<std::string>{"frames", "crops"}));
  const ReleaseCheckCounts& c = report.counts;
  EXPECT_EQ(c.objects, 2u);
  EXPECT_EQ(c.frame_folders, 8u);  // 2 modes × 2 splits × 2 objects
  EXPECT_EQ(c.frames, 24u);
  EXPECT_EQ(c.lines, 24u);
  EXPECT_EQ(c.crops, 16u);
  EXPECT_EQ(c.parts, 0u);
  EXPECT_TRUE(check(ReleaseFormat::hello_icubworld).ok());
}

TEST_F(HelloCheck, WithoutGeneratorJsonThePresetAndSizeComeFromTheTree) {
  fs::remove(root_ / "generator.json");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(report.ok()) << listing(report);
  EXPECT_EQ(report.format, ReleaseFormat::hello_icubworld);
  // The first frame sets the size: another one is a deviation against it.
  const fs::path frame = tree_.frames("robot", "test", "pig") / PresetTree::frame_name(1);
  PresetTree::write_png(frame, 32, 24, 1);
  const ReleaseCheckReport sized = check();
  EXPECT_TRUE(only(sized, "png.size", rel(frame))) << listing(sized);
  EXPECT_TRUE(says(sized,
                   "32×24 with 3 channels, not 64×48 with 3 channels (the size of "
                   "frames/human/train/bottle/00000.png)"));
}

TEST_F(HelloCheck, AFrameOfAnotherSize) {
  const fs::path frame = tree_.frames("human", "train", "pig") / PresetTree::frame_name(2);
  PresetTree::write_png(frame, 64, 40, 2);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "png.size", rel(frame)));
  EXPECT_TRUE(says(report, "(generator.json's resolution)"));
}

TEST_F(HelloCheck, AModeFolderOtherThanHumanAndRobot) {
  fs::rename(root_ / "frames/robot", root_ / "frames/robots");
  fs::rename(root_ / "crops/robot", root_ / "crops/robots");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "tree.mode", "frames/robots"));
  EXPECT_TRUE(has(report, "tree.mode", "frames/robot"));  // missing
  EXPECT_TRUE(only(report, "tree.mode", "crops/robots"));
  EXPECT_EQ(report.deviation_count, 3u) << listing(report);
}

TEST_F(HelloCheck, ASplitFolderOtherThanTrainAndTest) {
  fs::rename(root_ / "frames/human/test", root_ / "frames/human/validation");
  fs::rename(root_ / "crops/human/test", root_ / "crops/human/validation");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "tree.split", "frames/human/validation"));
  EXPECT_TRUE(has(report, "tree.split", "frames/human/test"));
  EXPECT_TRUE(only(report, "tree.split", "crops/human/validation"));
  EXPECT_EQ(report.deviation_count, 3u) << listing(report);
}

TEST_F(HelloCheck, ObjectFoldersThatDifferBetweenSplits) {
  fs::remove_all(tree_.frames("robot", "test", "pig"));
  fs::remove_all(tree_.crops("robot", "test", "pig"));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "objects.mismatch", "frames/robot/test"));
  EXPECT_TRUE(says(report, "no folder for pig"));
}

TEST_F(HelloCheck, CropsOfAnObjectWithoutFrames) {
  PresetTree::write_png(tree_.crops("human", "train", "octopus") / PresetTree::frame_name(0), 16,
                        16, 0);
  EXPECT_TRUE(only(check(), "crop.no_frame", "crops/human/train/octopus"));
}

TEST_F(HelloCheck, AFrameNameThatIsNotFiveDigits) {
  const fs::path folder = tree_.frames("human", "train", "bottle");
  fs::copy_file(folder / PresetTree::frame_name(0), folder / "0000.png");
  EXPECT_TRUE(only(check(), "frames.name", rel(folder / "0000.png")));
  fs::remove(folder / "0000.png");
  fs::copy_file(folder / PresetTree::frame_name(0), folder / "00000001.png");
  EXPECT_TRUE(only(check(), "frames.name", rel(folder / "00000001.png")));
}

TEST_F(HelloCheck, AGapInTheFrameNumbers) {
  const fs::path folder = tree_.frames("human", "train", "bottle");
  fs::rename(folder / PresetTree::frame_name(2), folder / PresetTree::frame_name(3));
  ReleaseTree::replace_line(info(), 3, PresetTree::no_box_line(3));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "frames.numbering", rel(folder / PresetTree::frame_name(2))));
  EXPECT_TRUE(says(report, "missing, with 00003.png in the folder"));
}

TEST_F(HelloCheck, AFrameFolderWithoutImgInfo) {
  fs::remove(info("robot", "test"));
  EXPECT_TRUE(only(check(), "img_info.missing", rel(info("robot", "test"))));
}

TEST_F(HelloCheck, AnImgInfoLineOfNineFields) {
  std::string line = PresetTree::human_line(1);
  ReleaseTree::append_line(info(), line.substr(0, line.rfind(' ')));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.field_count", rel(info()), 4));
  EXPECT_TRUE(says(report, "9 fields, not 10"));
}

TEST_F(HelloCheck, AHumanBoxOutsideTheImage) {
  ReleaseTree::replace_line(info(), 2,
                            PresetTree::frame_name(1) + " " + PresetTree::stamps(1) +
                                " 20 16 250 50 8 20 16");  // 50 + 20 > 64
  EXPECT_TRUE(only(check(), "img_info.box_outside", rel(info()), 2));
}

TEST_F(HelloCheck, AHumanCentroidOutsideTheImageAndNegativeBlobPixels) {
  ReleaseTree::replace_line(
      info(), 1, PresetTree::frame_name(0) + " " + PresetTree::stamps(0) + " 70 16 250 10 8 20 16");
  EXPECT_TRUE(only(check(), "img_info.centroid_outside", rel(info()), 1));
  ReleaseTree::replace_line(
      info(), 1, PresetTree::frame_name(0) + " " + PresetTree::stamps(0) + " 20 16 -1 10 8 20 16");
  EXPECT_TRUE(only(check(), "img_info.blob_pixels", rel(info()), 1));
}

TEST_F(HelloCheck, ANoBoxLineOtherThanMinusOnes) {
  ReleaseTree::replace_line(
      info(), 3, PresetTree::frame_name(2) + " " + PresetTree::stamps(2) + " -1 -1 0 -1 -1 -1 16");
  EXPECT_TRUE(only(check(), "img_info.no_box", rel(info()), 3));
}

TEST_F(HelloCheck, ARobotLineWithBlobPixels) {
  ReleaseTree::replace_line(
      info("robot"), 1,
      PresetTree::frame_name(0) + " " + PresetTree::stamps(0) + " 32 24 250 16 8 32 32");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.robot_box", rel(info("robot")), 1));
  EXPECT_TRUE(says(report, "bbpxN 250: robot-mode lines have -1"));
}

TEST_F(HelloCheck, ARobotBoxThatIsNotSquare) {
  ReleaseTree::replace_line(
      info("robot"), 2,
      PresetTree::frame_name(1) + " " + PresetTree::stamps(1) + " 32 23 -1 16 8 32 30");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.robot_box", rel(info("robot")), 2));
  EXPECT_TRUE(says(report, "is not square"));
}

TEST_F(HelloCheck, ARobotSquareOfAnotherSideThanTheCrops) {
  ReleaseTree::replace_line(
      info("robot"), 2,
      PresetTree::frame_name(1) + " " + PresetTree::stamps(1) + " 28 20 -1 16 8 24 24");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.robot_box", rel(info("robot")), 2));
  EXPECT_TRUE(says(report, "side 24 is not the robot crop side 32 (160·W/320 in robot mode)"));
}

TEST_F(HelloCheck, ACropOfTheWrongSide) {
  const fs::path crop = tree_.crops("human", "test", "pig") / PresetTree::frame_name(1);
  PresetTree::write_png(crop, 20, 20, 1);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "crop.size", rel(crop)));
  EXPECT_TRUE(says(report, "20×20 with 3 channels, not a square of side 16 with 3 channels"));
  // A robot-mode crop of the human side.
  const fs::path robot = tree_.crops("robot", "test", "pig") / PresetTree::frame_name(1);
  PresetTree::write_png(robot, 16, 16, 1);
  EXPECT_TRUE(has(check(), "crop.size", rel(robot)));
}

TEST_F(HelloCheck, ACropWithoutAFrame) {
  const fs::path crop = tree_.crops("human", "train", "pig") / PresetTree::frame_name(7);
  PresetTree::write_png(crop, 16, 16, 7);
  EXPECT_TRUE(only(check(), "crop.no_frame", rel(crop)));
}

TEST_F(HelloCheck, ACropOfAFrameWithoutABox) {
  const fs::path crop = tree_.crops("human", "train", "pig") / PresetTree::frame_name(2);
  PresetTree::write_png(crop, 16, 16, 2);
  EXPECT_TRUE(only(check(), "crop.no_box", rel(crop)));
}

TEST_F(HelloCheck, AFrameWithABoxButNoCrop) {
  const fs::path crop = tree_.crops("robot", "train", "bottle") / PresetTree::frame_name(1);
  fs::remove(crop);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "crop.missing", rel(crop)));
  EXPECT_TRUE(says(report, "no crop of frames/robot/train/bottle/00001.png"));
  // Without the object's crop folder, each of its boxes is missing its crop.
  fs::remove_all(tree_.crops("robot", "train", "bottle"));
  EXPECT_EQ(check().count_by_rule.at("crop.missing"), 2u);
}

TEST_F(HelloCheck, DecreasingTimes) {
  ReleaseTree::replace_line(info(), 3,
                            PresetTree::frame_name(2) + " 0.010000 0.010000 -1 -1 0 -1 -1 -1 -1");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.time_order", rel(info()), 3));
  EXPECT_TRUE(says(report, "img_t 0.010000 is before the line before's 0.050000"));
}

TEST_F(HelloCheck, NegativeAndEpochStamps) {
  ReleaseTree::replace_line(
      info(), 1, PresetTree::frame_name(0) + " -0.100000 -0.100000 20 16 250 10 8 20 16");
  EXPECT_TRUE(only(check(), "img_info.time", rel(info()), 1));
  ReleaseTree::replace_line(
      info(), 3,
      PresetTree::frame_name(2) + " 1466000548.100000 1466000548.100000 -1 -1 0 -1 -1 -1 -1");
  EXPECT_TRUE(has(check(), "img_info.time", rel(info()), 3));
}

TEST_F(HelloCheck, ABoxStampFarFromTheImageStamp) {
  ReleaseTree::replace_line(info(), 2,
                            PresetTree::frame_name(1) + " 0.050000 0.800000 20 16 250 10 8 20 16");
  EXPECT_TRUE(only(check(), "img_info.box_time", rel(info()), 2));
}

TEST_F(HelloCheck, LinesOutOfOrderTwiceOrWithoutAFrame) {
  ReleaseTree::replace_line(info(), 2, PresetTree::no_box_line(2));
  ReleaseTree::replace_line(info(), 3, PresetTree::human_line(1));
  ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "img_info.order", rel(info()), 3));
  ReleaseTree::replace_line(info(), 3, PresetTree::no_box_line(2));
  report = check();
  EXPECT_TRUE(has(report, "img_info.duplicate", rel(info()), 3));
  EXPECT_TRUE(has(report, "img_info.missing_line",
                  rel(tree_.frames("human", "train", "bottle") / PresetTree::frame_name(1))));
  ReleaseTree::append_line(info("human", "test"), PresetTree::no_box_line(3));
  EXPECT_TRUE(has(check(), "img_info.no_frame", rel(info("human", "test")), 4));
}

TEST_F(HelloCheck, ATruncatedOrGarbagePng) {
  const fs::path frame = tree_.frames("human", "test", "bottle") / PresetTree::frame_name(1);
  const std::string bytes = ReleaseTree::read_text(frame);
  ReleaseTree::write_text(frame, bytes.substr(0, bytes.size() / 2));
  EXPECT_TRUE(only(check(), "png.truncated", rel(frame)));
  ReleaseTree::write_text(frame, bytes.substr(0, 20));  // inside the IHDR header
  EXPECT_TRUE(only(check(), "png.truncated", rel(frame)));
  ReleaseTree::write_text(frame, std::string(2000, 'x'));
  EXPECT_TRUE(only(check(), "png.not_png", rel(frame)));
  std::string broken = bytes;
  broken[12] = 'X';  // the first chunk is no longer IHDR
  ReleaseTree::write_text(frame, broken);
  EXPECT_TRUE(only(check(), "png.malformed", rel(frame)));

  const fs::path crop = tree_.crops("human", "test", "bottle") / PresetTree::frame_name(0);
  const std::string crop_bytes = ReleaseTree::read_text(crop);
  ReleaseTree::write_text(frame, bytes);
  ReleaseTree::write_text(crop, crop_bytes.substr(0, crop_bytes.size() - 1));
  EXPECT_TRUE(only(check(), "png.truncated", rel(crop)));
}

TEST_F(HelloCheck, ACropLinkedOutOfTheTreeIsNotFollowed) {
  const fs::path outside = root_.string() + "-outside";
  PresetTree::write_png(outside / "crop.png", 16, 16, 0);
  const fs::path crop = tree_.crops("human", "test", "pig") / PresetTree::frame_name(0);
  fs::remove(crop);
  fs::create_symlink(outside / "crop.png", crop);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "tree.symlink_outside", rel(crop)));
  EXPECT_TRUE(has(report, "crop.missing", rel(crop)));
  EXPECT_EQ(report.deviation_count, 2u) << listing(report);
}

TEST_F(HelloCheck, GeneratorJsonOfAnotherPresetOrBroken) {
  ReleaseTree::write_text(root_ / "generator.json",
                          "{\"preset\": \"categorization\", \"resolution\": [64, 48]}");
  const ReleaseCheckReport report = check(ReleaseFormat::hello_icubworld);
  EXPECT_TRUE(only(report, "generator.preset", "generator.json"));
  EXPECT_TRUE(says(report,
                   "names the preset 'categorization', but the tree is checked as "
                   "hello-icubworld"));

  ReleaseTree::write_text(root_ / "generator.json", "{\"preset\": \"hello-icubworld\", ");
  EXPECT_TRUE(only(check(), "generator.malformed", "generator.json"));
  ReleaseTree::write_text(root_ / "generator.json", "{\"resolution\": [64, -48]}");
  const ReleaseCheckReport sized = check();
  EXPECT_TRUE(only(sized, "generator.malformed", "generator.json"));
  EXPECT_EQ(sized.format, ReleaseFormat::hello_icubworld);
}

TEST_F(HelloCheck, AnOverLongLineIsOneDeviation) {
  ReleaseTree::append_line(info(), std::string(5000, '0'));
  EXPECT_TRUE(only(check(), "line.too_long", rel(info()), 4));
}

TEST_F(HelloCheck, TheTreeCheckedAsIcwtIsNotOne) {
  EXPECT_TRUE(only(check(ReleaseFormat::icwt), "tree.not_icwt", "."));
}

TEST_F(CategorizationCheck, TheSmallValidTreeHasNoDeviation) {
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(report.ok()) << listing(report);
  EXPECT_EQ(report.format, ReleaseFormat::categorization);
  const ReleaseCheckCounts& c = report.counts;
  EXPECT_EQ(c.objects, 6u);  // mug1..3, car1..3
  EXPECT_EQ(c.frame_folders, 18u);
  EXPECT_EQ(c.frames, 36u);
  EXPECT_EQ(c.lines, 36u);
  EXPECT_EQ(c.crops, 18u);

  fs::remove(root_ / "generator.json");
  const ReleaseCheckReport inferred = check();
  EXPECT_TRUE(inferred.ok()) << listing(inferred);
  EXPECT_EQ(inferred.format, ReleaseFormat::categorization);
}

TEST_F(CategorizationCheck, ASetFolderOtherThanTheFive) {
  fs::rename(root_ / "frames/background", root_ / "frames/clutter");
  fs::rename(root_ / "crops/background", root_ / "crops/clutter");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "tree.set", "frames/clutter"));
  EXPECT_TRUE(has(report, "tree.set", "frames/background"));
  EXPECT_TRUE(only(report, "tree.set", "crops/clutter"));
  EXPECT_EQ(report.deviation_count, 3u) << listing(report);
}

// A run of some sets (generate --sets) records them in generator.json: only those are required.
TEST_F(CategorizationCheck, OnlyTheSetsGeneratorJsonNamesAreRequired) {
  std::size_t robot_folders = 0;
  for (const auto& category : fs::directory_iterator(root_ / "frames/robot"))
    robot_folders += std::size_t(std::distance(fs::directory_iterator(category.path()), {}));
  ASSERT_GT(robot_folders, 0u);
  const std::size_t all_folders = check().counts.frame_folders;
  fs::remove_all(root_ / "frames/robot");
  fs::remove_all(root_ / "crops/robot");
  EXPECT_TRUE(only(check(), "tree.set", "frames/robot"));  // no sets recorded: all five

  const std::string head = R"({"preset": "categorization", "resolution": [64, 48], "sets": )";
  ReleaseTree::write_text(root_ / "generator.json",
                          head + R"("train,demonstrator,categorization,background"})");
  const ReleaseCheckReport some = check();
  EXPECT_TRUE(some.ok()) << listing(some);
  EXPECT_EQ(some.counts.frame_folders, all_folders - robot_folders);

  ReleaseTree::write_text(root_ / "generator.json", head + R"("train,robot"})");
  const ReleaseCheckReport named = check();
  EXPECT_TRUE(only(named, "tree.set", "frames/robot"));
  EXPECT_TRUE(says(named, "generator.json's \"sets\" names it"));

  ReleaseTree::write_text(root_ / "generator.json", head + "5}");
  const ReleaseCheckReport malformed = check();
  EXPECT_TRUE(has(malformed, "generator.malformed", "generator.json"));
  EXPECT_TRUE(has(malformed, "tree.set", "frames/robot"));  // then all five are required
}

TEST_F(CategorizationCheck, CategoriesThatDifferBetweenSets) {
  fs::remove_all(root_ / "frames/robot/car");
  fs::remove_all(root_ / "crops/robot/car");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "categories.mismatch", "frames/robot"));
  EXPECT_TRUE(says(report, "no folder for car"));
}

TEST_F(CategorizationCheck, AnInstanceNameThatIsNotCategoryAndNumber) {
  fs::rename(tree_.instance("train", "mug", "mug2"), tree_.instance("train", "mug", "mug02"));
  fs::rename(tree_.category_crops("train", "mug") / "mug2_00000.png",
             tree_.category_crops("train", "mug") / "mug02_00000.png");
  EXPECT_TRUE(only(check(), "object.name", "frames/train/mug/mug02"));
}

TEST_F(CategorizationCheck, RobotSetLinesAreRobotMode) {
  const fs::path info = tree_.instance("robot", "car", "car2") / "img_info.txt";
  ReleaseTree::replace_line(info, 1, PresetTree::human_line(0));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "img_info.robot_box", rel(info), 1));
  EXPECT_EQ(report.count_by_rule.at("img_info.robot_box"), 2u) << listing(report);  // -1, square
  EXPECT_EQ(report.deviation_count, 2u) << listing(report);
  // And a human set's line is not.
  const fs::path human = tree_.instance("demonstrator", "mug", "mug1") / "img_info.txt";
  ReleaseTree::replace_line(human, 1, PresetTree::robot_line(0));
  EXPECT_TRUE(has(check(), "img_info.blob_pixels", rel(human), 1));
}

TEST_F(CategorizationCheck, ACropOfTheHumanSideInTheRobotSet) {
  const fs::path crop = tree_.category_crops("robot", "mug") / "mug1_00000.png";
  PresetTree::write_png(crop, 16, 16, 0);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "crop.size", rel(crop)));
  EXPECT_TRUE(says(report, "not a square of side 32 with 3 channels (320·W/640 in the robot set"));
}

TEST_F(CategorizationCheck, CropsWithoutAFrameOrOfNoInstance) {
  const fs::path folder = tree_.category_crops("train", "mug");
  PresetTree::write_png(folder / "mug1_00004.png", 16, 16, 4);
  PresetTree::write_png(folder / "mug7_00000.png", 16, 16, 0);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "crop.no_frame", rel(folder / "mug1_00004.png")));
  EXPECT_TRUE(only(report, "crop.no_frame", rel(folder / "mug7_00000.png")));
  EXPECT_EQ(report.deviation_count, 2u) << listing(report);
}

TEST_F(CategorizationCheck, ACropOfAFrameWithoutABoxAndACropName) {
  const fs::path folder = tree_.category_crops("background", "car");
  PresetTree::write_png(folder / "car1_00001.png", 16, 16, 1);
  EXPECT_TRUE(only(check(), "crop.no_box", rel(folder / "car1_00001.png")));
  fs::remove(folder / "car1_00001.png");
  PresetTree::write_png(folder / "car1.png", 16, 16, 1);
  EXPECT_TRUE(only(check(), "crop.name", rel(folder / "car1.png")));
}

TEST_F(CategorizationCheck, AFrameWithABoxButNoCrop) {
  const fs::path crop = tree_.category_crops("categorization", "car") / "car3_00000.png";
  fs::remove(crop);
  EXPECT_TRUE(only(check(), "crop.missing", rel(crop)));
}

TEST_F(CategorizationCheck, ATruncatedFrame) {
  const fs::path frame = tree_.instance("train", "mug", "mug1") / PresetTree::frame_name(0);
  const std::string bytes = ReleaseTree::read_text(frame);
  ReleaseTree::write_text(frame, bytes.substr(0, bytes.size() - 4));
  EXPECT_TRUE(only(check(), "png.truncated", rel(frame)));
}

TEST(PresetFormat, AFolderOfNoKnownFormat) {
  const fs::path root =
      fs::temp_directory_path() / ("icub-preset-check-" + std::to_string(::getpid()) + "-none");
  fs::remove_all(root);
  fs::create_directories(root / "misc");
  ReleaseCheckReport report = check_icubworld_release(root);
  EXPECT_TRUE(only(report, "tree.not_icubworld", "."));
  EXPECT_EQ(report.format, ReleaseFormat::automatic);
  EXPECT_TRUE(says(report, "no frames or crops folder"));

  fs::create_directories(root / "frames/left");
  report = check_icubworld_release(root);
  EXPECT_TRUE(only(report, "tree.not_icubworld", "."));
  EXPECT_TRUE(says(report, "frames/ holds neither human/ and robot/"));

  // Asked for, the preset's rules report what is not there.
  ReleaseCheckOptions options;
  options.format = ReleaseFormat::categorization;
  report = check_icubworld_release(root, options);
  EXPECT_TRUE(has(report, "tree.set", "frames/left"));
  EXPECT_TRUE(has(report, "tree.set", "frames/robot"));
  EXPECT_TRUE(has(report, "crop.missing", "crops"));
  fs::remove_all(root);
}

TEST(PresetFormat, TheFormatNames) {
  EXPECT_EQ(kReleaseFormatNames.parse("hello-icubworld"), ReleaseFormat::hello_icubworld);
  EXPECT_EQ(kReleaseFormatNames.print(ReleaseFormat::automatic), "auto");
  EXPECT_THROW(kReleaseFormatNames.parse("icubworld28"), icub::Error);
}

}  // namespace
}  // namespace icub::datasets
