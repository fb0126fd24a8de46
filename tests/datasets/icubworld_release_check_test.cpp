// The checker of released iCubWorld Transformations trees: a small valid tree (written by
// support/icubworld_release_tree.hpp) has no deviation; each broken copy is reported with the
// exact rule and the file (and line) at fault; hostile input (truncated and garbage JPEGs,
// over-long lines, links out of the tree, unreadable files) is a deviation, not a crash; and
// checking never writes into the tree.
#include "datasets/icubworld_release_check.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "common/error.hpp"
#include "support/icubworld_check_test.hpp"
#include "support/icubworld_release_tree.hpp"

namespace icub::datasets {
namespace {
namespace fs = std::filesystem;
using icub::testing::has;
using icub::testing::listing;
using icub::testing::only;
using icub::testing::ReleaseTree;

class ReleaseCheckTest : public icub::testing::TreeCheckTest<ReleaseTree> {
 protected:
  ReleaseCheckTest() : TreeCheckTest("release-check") {}
  ReleaseCheckReport check(bool frame_count = false) const {
    ReleaseCheckOptions options;
    options.check_frame_count = frame_count;
    return check_icubworld_release(root_, options);
  }
  fs::path left(const std::string& set = "ROT2D", int day = 3) const {
    return tree_.eye(set, day, "left");
  }
  const std::string object_ = ReleaseTree::kObject;
  const int b_ = ReleaseTree::base("ROT2D", 3);  // ROT2D/day3: left b, b+1, b+3; right b, b+2, b+3
};

TEST_F(ReleaseCheckTest, TheSmallValidTreeHasNoDeviation) {
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(report.ok()) << listing(report);
  EXPECT_EQ(report.deviation_count, 0u);
  EXPECT_EQ(report.format, ReleaseFormat::icwt);
  EXPECT_EQ(report.top_folders, (std::vector<std::string>{"part3", "part3_cropped", "Images",
                                                          "Annotations", "ImageSets"}));
  const ReleaseCheckCounts& c = report.counts;
  EXPECT_EQ(c.parts, 1u);
  EXPECT_EQ(c.cropped_parts, 1u);
  EXPECT_EQ(c.objects, 4u);         // mug1 in part3, part3_cropped, Images, Annotations
  EXPECT_EQ(c.frame_folders, 11u);  // 2 sets × 2 days × 2 eyes, 2 crop folders, 1 in Images
  EXPECT_EQ(c.frames, 29u);         // 8 × 3 + 4 crops + 1
  EXPECT_EQ(c.lines, 8u * 3 + 4 * 2 + 1);  // img_info.txt, img_info_LR.txt, ImageSets
  EXPECT_EQ(c.annotations, 1u);
  EXPECT_EQ(c.image_set_ids, 1u);
}

TEST_F(ReleaseCheckTest, ShortFoldersAreDeviationsWhenTheFrameCountIsChecked) {
  const ReleaseCheckReport report = check(true);
  EXPECT_EQ(report.deviation_count, 11u) << listing(report);
  EXPECT_TRUE(only(report, "frame.count", rel(left())));
  EXPECT_TRUE(has(report, "frame.count", "part3_cropped/mug/mug1/ROT2D/day4/left"));
  EXPECT_NE(report.deviations.front().message.find("3 frames"), std::string::npos);

  ReleaseCheckOptions options;
  options.max_reported = 3;
  const ReleaseCheckReport capped = check_icubworld_release(root_, options);
  EXPECT_EQ(capped.deviations.size(), 3u);
  EXPECT_EQ(capped.deviation_count, 11u);
  EXPECT_EQ(capped.count_by_rule.at("frame.count"), 11u);
}

TEST_F(ReleaseCheckTest, ACategoryUnderAnotherPartOrOutsideTheTable) {
  fs::create_directories(root_ / "part1");
  fs::rename(root_ / "part3/mug", root_ / "part1/mug");
  fs::remove(root_ / "part3");
  ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "category.wrong_part", "part1/mug")) << listing(report);
  EXPECT_NE(report.deviations.front().message.find("belongs in part3"), std::string::npos);

  fs::rename(root_ / "part1/mug", root_ / "part1/cup");
  report = check();
  EXPECT_TRUE(only(report, "category.unknown", "part1/cup"));
}

TEST_F(ReleaseCheckTest, ACategoryNameWithAnUnderscore) {
  fs::rename(root_ / "part3/mug", root_ / "part3/mug_big");
  EXPECT_TRUE(only(check(), "category.underscore", "part3/mug_big"));
}

TEST_F(ReleaseCheckTest, AnObjectFolderThatIsNotCategoryAndNumber) {
  fs::rename(root_ / object_, root_ / "part3/mug/mug11");
  EXPECT_TRUE(only(check(), "object.name", "part3/mug/mug11"));
}

TEST_F(ReleaseCheckTest, AnUnknownSetName) {
  fs::rename(root_ / object_ / "SCALE", root_ / object_ / "ROT4D");
  EXPECT_TRUE(only(check(), "set.unknown", object_ + "/ROT4D"));
}

TEST_F(ReleaseCheckTest, ThreeDayFoldersInASet) {
  fs::copy(tree_.day("ROT2D", 4), tree_.day("ROT2D", 5), fs::copy_options::recursive);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "day.count", object_ + "/ROT2D"));
  EXPECT_NE(report.deviations.front().message.find("3 day folders (day3, day4, day5)"),
            std::string::npos);
}

TEST_F(ReleaseCheckTest, TwoDaysThatAreNotAPair) {
  fs::rename(tree_.day("SCALE", 4), tree_.day("SCALE", 5));
  EXPECT_TRUE(only(check(), "day.pair", object_ + "/SCALE"));
}

TEST_F(ReleaseCheckTest, AnotherPairOfDaysInAnotherSet) {
  fs::rename(tree_.day("SCALE", 3), tree_.day("SCALE", 1));
  fs::rename(tree_.day("SCALE", 4), tree_.day("SCALE", 2));
  EXPECT_TRUE(only(check(), "day.pair_mismatch", object_ + "/SCALE"));
}

TEST_F(ReleaseCheckTest, AFrameNameThatIsNotEightDigits) {
  fs::copy_file(left() / ReleaseTree::frame_name(b_), left() / "5481.jpg");
  EXPECT_TRUE(only(check(), "frame.name", rel(left() / "5481.jpg")));
}

TEST_F(ReleaseCheckTest, TheRightEyeWithoutImgInfo) {
  const fs::path right = tree_.eye("ROT2D", 3, "right");
  fs::remove(right / "img_info.txt");
  EXPECT_TRUE(only(check(), "img_info.missing", rel(right / "img_info.txt")));
}

TEST_F(ReleaseCheckTest, AnImgInfoLineOfNineFields) {
  std::string line = ReleaseTree::info_line(b_ + 2, false);
  line = line.substr(0, line.rfind(' '));
  ReleaseTree::append_line(left() / "img_info.txt", line);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.field_count", rel(left() / "img_info.txt"), 4));
  EXPECT_NE(report.deviations.front().message.find("9 fields, not 10"), std::string::npos);
}

TEST_F(ReleaseCheckTest, AFieldThatIsNotANumber) {
  std::string line = ReleaseTree::info_line(b_ + 1, false);
  line.replace(line.rfind(' '), std::string::npos, " 80.5");
  ReleaseTree::replace_line(left() / "img_info.txt", 2, line);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.field", rel(left() / "img_info.txt"), 2));
  EXPECT_NE(report.deviations.front().message.find("bb_h: '80.5' is not an integer"),
            std::string::npos);
}

TEST_F(ReleaseCheckTest, ANoBoxLine) {
  const double t = ReleaseTree::image_time(b_ + 1, false);
  ReleaseTree::replace_line(left() / "img_info.txt", 2,
                            ReleaseTree::frame_name(b_ + 1) + " " + ReleaseTree::stamp(t) + " " +
                                ReleaseTree::stamp(t) + " -1 -1 0 -1 -1 -1 -1");
  EXPECT_TRUE(only(check(), "img_info.no_box", rel(left() / "img_info.txt"), 2));
}

TEST_F(ReleaseCheckTest, RobotModeBlobPixelsOfMinusOneAreAllowed) {
  const double t = ReleaseTree::image_time(b_ + 1, false);
  ReleaseTree::replace_line(left() / "img_info.txt", 2,
                            ReleaseTree::frame_name(b_ + 1) + " " + ReleaseTree::stamp(t) + " " +
                                ReleaseTree::stamp(t) + " 320 240 -1 280 200 80 80");
  EXPECT_TRUE(check().ok());
}

TEST_F(ReleaseCheckTest, OddCoordinatesAndBlobPixelsNotAMultipleOfFour) {
  const double t = ReleaseTree::image_time(b_ + 1, false);
  ReleaseTree::replace_line(left() / "img_info.txt", 2,
                            ReleaseTree::frame_name(b_ + 1) + " " + ReleaseTree::stamp(t) + " " +
                                ReleaseTree::stamp(t) + " 321 240 1201 280 200 80 80");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.odd", rel(left() / "img_info.txt"), 2));
  EXPECT_NE(report.deviations.front().message.find("bb_cx 321 odd; bbpxN 1201 not a multiple"),
            std::string::npos)
      << listing(report);
}

TEST_F(ReleaseCheckTest, ABoxOutsideTheImage) {
  const double t = ReleaseTree::image_time(b_ + 1, false);
  ReleaseTree::replace_line(left() / "img_info.txt", 2,
                            ReleaseTree::frame_name(b_ + 1) + " " + ReleaseTree::stamp(t) + " " +
                                ReleaseTree::stamp(t) + " 320 240 1200 600 200 80 80");
  EXPECT_TRUE(only(check(), "img_info.box_outside", rel(left() / "img_info.txt"), 2));
}

TEST_F(ReleaseCheckTest, ABoxStampFarFromTheImageStamp) {
  const double t = ReleaseTree::image_time(b_ + 1, false);
  ReleaseTree::replace_line(left() / "img_info.txt", 2,
                            ReleaseTree::frame_name(b_ + 1) + " " + ReleaseTree::stamp(t) + " " +
                                ReleaseTree::stamp(t - 0.8) + " 320 240 1200 280 200 80 80");
  EXPECT_TRUE(only(check(), "img_info.box_time", rel(left() / "img_info.txt"), 2));
}

TEST_F(ReleaseCheckTest, AnImageStampBeforeTheLineBefore) {
  const double t = ReleaseTree::image_time(b_, false) - 0.05;
  ReleaseTree::replace_line(left() / "img_info.txt", 2,
                            ReleaseTree::frame_name(b_ + 1) + " " + ReleaseTree::stamp(t) + " " +
                                ReleaseTree::stamp(t) + " 320 240 1200 280 200 80 80");
  EXPECT_TRUE(only(check(), "img_info.time_order", rel(left() / "img_info.txt"), 2));
}

TEST_F(ReleaseCheckTest, AStampThatIsNotSecondsSinceTheEpoch) {
  ReleaseTree::replace_line(left() / "img_info.txt", 1,
                            ReleaseTree::frame_name(b_) +
                                " 2194.343745 2194.343235 320 240 1200 "
                                "280 200 80 80");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "img_info.time", rel(left() / "img_info.txt"), 1));
  // The left frame's stamp in img_info_LR.txt no longer matches.
  EXPECT_TRUE(has(report, "lr.time_mismatch", rel(tree_.day("ROT2D", 3) / "img_info_LR.txt"), 1));
}

TEST_F(ReleaseCheckTest, NamesOutOfOrderAndTwice) {
  const fs::path info = left() / "img_info.txt";
  ReleaseTree::replace_line(info, 2, ReleaseTree::info_line(b_ + 3, false));
  ReleaseTree::replace_line(info, 3, ReleaseTree::info_line(b_ + 1, false));
  ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "img_info.order", rel(info), 3));
  ReleaseTree::replace_line(info, 3, ReleaseTree::info_line(b_ + 3, false));
  report = check();
  EXPECT_TRUE(has(report, "img_info.duplicate", rel(info), 3));
  EXPECT_TRUE(has(report, "img_info.missing_line", rel(left() / ReleaseTree::frame_name(b_ + 1))));
}

TEST_F(ReleaseCheckTest, AFrameWithoutALine) {
  ReleaseTree::remove_line(left() / "img_info.txt", 2);
  EXPECT_TRUE(
      only(check(), "img_info.missing_line", rel(left() / ReleaseTree::frame_name(b_ + 1))));
}

TEST_F(ReleaseCheckTest, ALineWithoutAFrame) {
  fs::remove(left() / ReleaseTree::frame_name(b_ + 1));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "img_info.no_frame", rel(left() / "img_info.txt"), 2));
}

TEST_F(ReleaseCheckTest, AnLrLineNamingAFrameTheRightEyeDoesNotHave) {
  const double l = ReleaseTree::image_time(b_ + 1, false), r = l + 0.004;
  const fs::path lr = tree_.day("ROT2D", 3) / "img_info_LR.txt";
  ReleaseTree::append_line(lr, ReleaseTree::frame_name(b_ + 1) + " " + ReleaseTree::stamp(r) + " " +
                                   ReleaseTree::stamp(r) + " 320 240 " +
                                   ReleaseTree::frame_name(b_ + 1) + " " + ReleaseTree::stamp(l) +
                                   " " + ReleaseTree::stamp(l) + " 320 240 1200 280 200 80 80");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "lr.no_frame", rel(lr), 3));
  EXPECT_NE(report.deviations.front().message.find("imgR_name 00000011.jpg is not a frame of "
                                                   "right/"),
            std::string::npos);
}

TEST_F(ReleaseCheckTest, AnLrStampThatIsNotTheEyesStamp) {
  const int n = b_;
  const double r = ReleaseTree::image_time(n, true), l = ReleaseTree::image_time(n, false) + 0.01;
  const fs::path lr = tree_.day("ROT2D", 3) / "img_info_LR.txt";
  ReleaseTree::replace_line(lr, 1,
                            ReleaseTree::frame_name(n) + " " + ReleaseTree::stamp(r) + " " +
                                ReleaseTree::stamp(r) + " 320 240 " + ReleaseTree::frame_name(n) +
                                " " + ReleaseTree::stamp(l) + " " + ReleaseTree::stamp(l) +
                                " 320 240 1200 280 200 80 80");
  EXPECT_TRUE(only(check(), "lr.time_mismatch", rel(lr), 1));
}

TEST_F(ReleaseCheckTest, AnLrPairTooFarApart) {
  // Frame b+3 of the right eye 0.1 s later, in its img_info.txt and in the pair.
  const int n = b_ + 3;
  const double r = ReleaseTree::image_time(n, true) + 0.1, l = ReleaseTree::image_time(n, false);
  ReleaseTree::replace_line(tree_.eye("ROT2D", 3, "right") / "img_info.txt", 3,
                            ReleaseTree::frame_name(n) + " " + ReleaseTree::stamp(r) + " " +
                                ReleaseTree::stamp(r) + " 320 240 1200 280 200 80 80");
  const fs::path lr = tree_.day("ROT2D", 3) / "img_info_LR.txt";
  ReleaseTree::replace_line(lr, 2,
                            ReleaseTree::frame_name(n) + " " + ReleaseTree::stamp(r) + " " +
                                ReleaseTree::stamp(r) + " 320 240 " + ReleaseTree::frame_name(n) +
                                " " + ReleaseTree::stamp(l) + " " + ReleaseTree::stamp(l) +
                                " 320 240 1200 280 200 80 80");
  EXPECT_TRUE(only(check(), "lr.pair_time", rel(lr), 2));
}

TEST_F(ReleaseCheckTest, ADayWithoutLrFileOrRightEye) {
  const fs::path lr = tree_.day("SCALE", 4) / "img_info_LR.txt";
  fs::remove(lr);
  EXPECT_TRUE(only(check(), "lr.missing", rel(lr)));
  fs::remove_all(tree_.eye("SCALE", 3, "right"));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "eye.missing", rel(tree_.eye("SCALE", 3, "right"))));
  EXPECT_EQ(report.deviation_count, 2u) << listing(report);
}

TEST_F(ReleaseCheckTest, ACropLargerThan256) {
  const fs::path crop =
      root_ / "part3_cropped/mug/mug1/ROT2D/day3/left" / ReleaseTree::frame_name(b_);
  ReleaseTree::write_jpeg(crop, 300, 300, 1);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "cropped.size", rel(crop)));
  EXPECT_NE(report.deviations.front().message.find("300×300"), std::string::npos);
}

TEST_F(ReleaseCheckTest, ACropOfNoFrameAndASmallerCrop) {
  const fs::path folder = root_ / "part3_cropped/mug/mug1/ROT2D/day3/left";
  ReleaseTree::write_jpeg(folder / ReleaseTree::frame_name(b_ + 3), 200, 240, 1);  // padded: fine
  ReleaseTree::write_jpeg(folder / ReleaseTree::frame_name(b_ + 2), 256, 256, 1);  // right only
  EXPECT_TRUE(only(check(), "cropped.not_in_full", rel(folder / ReleaseTree::frame_name(b_ + 2))));
}

TEST_F(ReleaseCheckTest, AFrameOfAnotherSize) {
  const fs::path frame = left() / ReleaseTree::frame_name(b_ + 1);
  ReleaseTree::write_jpeg(frame, 320, 240, 1);
  EXPECT_TRUE(only(check(), "jpeg.size", rel(frame)));
}

TEST_F(ReleaseCheckTest, AnAnnotationWithoutAFieldOfItsBox) {
  std::string xml = ReleaseTree::read_text(tree_.annotation());
  const std::size_t at = xml.find("\t\t\t<ymax>280</ymax>\n");
  ASSERT_NE(at, std::string::npos);
  xml.erase(at, std::string("\t\t\t<ymax>280</ymax>\n").size());
  ReleaseTree::write_text(tree_.annotation(), xml);
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "annotation.missing_field", rel(tree_.annotation())));
  EXPECT_EQ(report.deviations.front().message, "no <object/bndbox/ymax>");
}

TEST_F(ReleaseCheckTest, AnAnnotationNamingTheCategoryInsteadOfTheObject) {
  std::string xml = ReleaseTree::read_text(tree_.annotation());
  xml.replace(xml.find("<name>mug1</name>"), 17, "<name>mug</name>");
  ReleaseTree::write_text(tree_.annotation(), xml);
  EXPECT_TRUE(only(check(), "annotation.field", rel(tree_.annotation())));
}

TEST_F(ReleaseCheckTest, AnAnnotationBoxOutsideTheImageAndBrokenXml) {
  std::string xml = ReleaseTree::read_text(tree_.annotation());
  xml.replace(xml.find("<xmax>360</xmax>"), 16, "<xmax>700</xmax>");
  ReleaseTree::write_text(tree_.annotation(), xml);
  EXPECT_TRUE(only(check(), "annotation.box", rel(tree_.annotation())));

  ReleaseTree::write_text(tree_.annotation(), xml.substr(0, xml.find("</object>")));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(only(report, "annotation.xml", rel(tree_.annotation())));
}

TEST_F(ReleaseCheckTest, AnAnnotationWithoutItsImage) {
  fs::remove(root_ / "Images/mug/mug1/ROT2D/day3/left" / ReleaseTree::frame_name(b_));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "annotation.no_image", rel(tree_.annotation())));
  EXPECT_TRUE(has(report, "imagesets.no_image", "ImageSets/train.txt", 1));
}

TEST_F(ReleaseCheckTest, AnImageSetIdWithoutAnnotation) {
  const std::string id = "mug/mug1/ROT2D/day3/left/" + ReleaseTree::frame_name(b_ + 3, "");
  ReleaseTree::append_line(root_ / "ImageSets/train.txt", id);
  ReleaseTree::append_line(root_ / "ImageSets/train.txt", "mug/mug1/ROT2D/day3/left/147");
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "imagesets.no_annotation", "ImageSets/train.txt", 2));
  EXPECT_TRUE(has(report, "imagesets.id", "ImageSets/train.txt", 3));
  for (const ReleaseDeviation& d : report.deviations)
    EXPECT_TRUE(d.rule == "imagesets.no_annotation" || d.rule == "imagesets.no_image" ||
                d.rule == "imagesets.id")
        << listing(report);
}

TEST_F(ReleaseCheckTest, ATruncatedJpegAndGarbage) {
  const fs::path frame = left() / ReleaseTree::frame_name(b_ + 1);
  const std::string bytes = ReleaseTree::read_text(frame);
  ReleaseTree::write_text(frame, bytes.substr(0, bytes.size() / 2));
  EXPECT_TRUE(only(check(), "jpeg.truncated", rel(frame)));

  ReleaseTree::write_text(frame, bytes.substr(0, 40));  // cut inside the headers
  EXPECT_TRUE(only(check(), "jpeg.truncated", rel(frame)));

  ReleaseTree::write_text(frame, std::string(5000, 'x'));
  EXPECT_TRUE(only(check(), "jpeg.not_jpeg", rel(frame)));

  ReleaseTree::write_text(frame, "");
  EXPECT_TRUE(only(check(), "jpeg.not_jpeg", rel(frame)));

  std::string broken = bytes;
  broken[2] = 0x12;  // the first segment's marker
  ReleaseTree::write_text(frame, broken);
  EXPECT_TRUE(only(check(), "jpeg.malformed", rel(frame)));
}

TEST_F(ReleaseCheckTest, AnOverLongLineIsOneDeviation) {
  const fs::path info = left() / "img_info.txt";
  ReleaseTree::append_line(info, std::string(5000, 'x'));
  EXPECT_TRUE(only(check(), "line.too_long", rel(info), 4));

  // A file of one 8 MB line: read in bounded memory, one deviation.
  ReleaseTree::write_text(tree_.day("ROT2D", 3) / "img_info_LR.txt", std::string(8 << 20, '7'));
  const ReleaseCheckReport report = check();
  EXPECT_TRUE(has(report, "line.too_long", rel(tree_.day("ROT2D", 3) / "img_info_LR.txt"), 1));
  EXPECT_EQ(report.count_by_rule.at("line.too_long"), 2u);
}

TEST_F(ReleaseCheckTest, LinksOutOfTheTreeAreNotFollowed) {
  const fs::path outside = root_.string() + "-outside";
  ReleaseTree::write_jpeg(outside / "frame.jpg", 640, 480, 1);
  fs::create_symlink(outside / "frame.jpg", left() / ReleaseTree::frame_name(b_ + 2));
  fs::create_directory_symlink(outside, root_ / object_ / "MIX");
  const ReleaseCheckReport report = check();
  fs::remove_all(outside);
  EXPECT_TRUE(has(report, "tree.symlink_outside", rel(left() / ReleaseTree::frame_name(b_ + 2))));
  EXPECT_TRUE(only(report, "tree.symlink_outside", object_ + "/MIX"));
  EXPECT_EQ(report.deviation_count, 2u);
}

TEST_F(ReleaseCheckTest, AnUnreadableFileIsNamed) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files without read permission";
  const fs::path info = left() / "img_info.txt";
  fs::permissions(info, fs::perms::none);
  const fs::path day = tree_.day("SCALE", 3);
  fs::permissions(day, fs::perms::none);
  const ReleaseCheckReport report = check();
  fs::permissions(day, fs::perms::owner_all);
  EXPECT_TRUE(has(report, "file.unreadable", rel(info)));
  EXPECT_TRUE(has(report, "tree.unreadable", rel(day)));
  EXPECT_NE(report.deviations.front().message.find("Permission denied"), std::string::npos)
      << listing(report);
}

TEST_F(ReleaseCheckTest, AFolderThatIsNotATree) {
  const fs::path empty = root_ / "ImageSets";
  ReleaseCheckOptions options;
  options.check_frame_count = false;
  // None of the formats.
  const ReleaseCheckReport any = check_icubworld_release(empty, options);
  EXPECT_TRUE(only(any, "tree.not_icubworld", "."));
  EXPECT_EQ(any.format, ReleaseFormat::automatic);
  // Asked for iCWT.
  options.format = ReleaseFormat::icwt;
  const ReleaseCheckReport report = check_icubworld_release(empty, options);
  EXPECT_TRUE(only(report, "tree.not_icwt", "."));
  EXPECT_EQ(report.format, ReleaseFormat::icwt);
  EXPECT_NE(report.deviations.front().message.find("no part1 .. part4"), std::string::npos);
  EXPECT_THROW(check_icubworld_release(root_ / "ImageSets/train.txt", options), icub::Error);
  EXPECT_THROW(check_icubworld_release(root_ / "nowhere", options), icub::Error);
}

// Every entry's type, size and modification time: what a write would change.
std::map<std::string, std::tuple<int, std::uintmax_t, long long>> snapshot(const fs::path& root) {
  std::map<std::string, std::tuple<int, std::uintmax_t, long long>> entries;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    struct stat s {};
    ::lstat(entry.path().c_str(), &s);
    entries[entry.path().string()] = {int(s.st_mode), std::uintmax_t(s.st_size),
                                      s.st_mtim.tv_sec * 1000000000LL + s.st_mtim.tv_nsec};
  }
  struct stat s {};
  ::lstat(root.c_str(), &s);
  entries["."] = {int(s.st_mode), 0, s.st_mtim.tv_sec * 1000000000LL + s.st_mtim.tv_nsec};
  return entries;
}

TEST_F(ReleaseCheckTest, CheckingNeverWritesIntoTheTree) {
  // Deviations of every kind of file are found on the way.
  ReleaseTree::append_line(left() / "img_info.txt", "x");
  ReleaseTree::append_line(root_ / "ImageSets/train.txt", "y");
  const auto before = snapshot(root_);
  for (const auto& entry : fs::recursive_directory_iterator(root_))
    fs::permissions(entry.path(),
                    fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                    fs::perm_options::remove);
  fs::permissions(root_, fs::perms::owner_write, fs::perm_options::remove);
  const ReleaseCheckReport report = check(true);
  fs::permissions(root_, fs::perms::owner_write, fs::perm_options::add);
  for (const auto& entry : fs::recursive_directory_iterator(root_))
    fs::permissions(entry.path(), fs::perms::owner_write, fs::perm_options::add);
  EXPECT_EQ(report.count_by_rule.at("frame.count"), 11u);
  EXPECT_EQ(report.count_by_rule.at("img_info.field_count"), 1u);
  EXPECT_EQ(report.count_by_rule.at("imagesets.id"), 1u);
  // The test itself changed (and restored) the permissions: the rest must be as it was.
  const auto after = snapshot(root_);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [path, state] : before) {
    ASSERT_TRUE(after.contains(path)) << path;
    EXPECT_EQ(std::get<1>(state), std::get<1>(after.at(path))) << path;
    EXPECT_EQ(std::get<2>(state), std::get<2>(after.at(path))) << path;
    EXPECT_EQ(std::get<0>(state) & S_IFMT, std::get<0>(after.at(path)) & S_IFMT) << path;
  }
}

TEST(ReleasedLineParsers, ReadTheFieldsAndNameTheBadOne) {
  const ReleasedImgInfoLine line = parse_released_img_info_line(
      "00005481.jpg 1466000548.100000 1466000548.080000 320 240 1200 280 200 80 82");
  EXPECT_EQ(line.name, "00005481.jpg");
  EXPECT_DOUBLE_EQ(line.image_time, 1466000548.1);
  EXPECT_DOUBLE_EQ(line.box_time, 1466000548.08);
  EXPECT_EQ(std::tie(line.centroid_x, line.centroid_y, line.blob_pixels, line.top_left_x,
                     line.top_left_y, line.width, line.height),
            std::make_tuple(320, 240, 1200, 280, 200, 80, 82));
  try {
    (void)parse_released_img_info_line("a 1 2 3 4 5 6 7 8.5 9");
    FAIL() << "8.5 read as bb_w";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field(), "bb_w");
  }
  try {
    (void)parse_released_img_info_line("a 1 2 3 4 5 6 7 8 9 10");
    FAIL() << "11 fields read";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field(), "fields");
  }
  EXPECT_THROW((void)parse_released_img_info_line("a nan 2 3 4 5 6 7 8 9"), icub::Error);

  const ImgInfoLrLine pair = parse_img_info_lr_line(
      "00000012.jpg 10.5 10.4 100 102 00000013.jpg 10.49 10.48 104 106 -1 80 82 40 42");
  EXPECT_EQ(pair.right_name, "00000012.jpg");
  EXPECT_DOUBLE_EQ(pair.right_image_time, 10.5);
  EXPECT_EQ(pair.right_centroid_y, 102);
  EXPECT_EQ(pair.left.name, "00000013.jpg");
  EXPECT_DOUBLE_EQ(pair.left.box_time, 10.48);
  EXPECT_EQ(pair.left.blob_pixels, -1);
  EXPECT_EQ(pair.left.height, 42);
  try {
    (void)parse_img_info_lr_line(
        "00000012.jpg 10.5 10.4 100 102 00000013.jpg x 10.48 104 106 -1 80 82 40 42");
    FAIL() << "x read as imgL_t";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field(), "imgL_t");
  }
}

}  // namespace
}  // namespace icub::datasets
