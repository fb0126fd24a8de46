// Dataset writer infrastructure: layout paths, shards, img_info.txt lines, the JSON-lines
// manifest, sequence completion and resume after a killed run, progress reports.
#include "datasets/dataset_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "common/progress_reporter.hpp"
#include "datasets/sequence_record.hpp"

namespace icub::datasets {
namespace {
namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("icub-dataset-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

SequenceKey categorization_key(const std::string& instance, const std::string& set = "train") {
  SequenceKey key;
  key.preset = DatasetPreset::categorization;
  key.set = set;
  key.split = set == "train" ? "train" : "test";
  key.category = "mug";
  key.instance = instance;
  return key;
}

ManifestRecord sample_record() {
  ManifestRecord r;
  r.image = "frames/train/mug/mug1/00003.png";
  r.crop = "crops/train/mug/mug1_00003.png";
  r.t = 0.1 / 3.0;
  r.mode = sim::ExplorationMode::human;
  r.split = "train";
  r.set = "train";
  r.category = "mug";
  r.instance = "mug1";
  r.day = 2;
  r.box_detected = perception::ImageBox{10.5, 20, 40, 30.25};
  r.iou = 0.123456789012345;
  r.visible_fraction = 0.75;
  r.joints = {{"neck_pitch", -0.1}, {"r_wrist_prosup", 1e-17}, {"eyes_tilt", 0.3}};
  r.camera_pose = {0.1, -0.2, 0.3, 0.5, 0.5, -0.5, 0.5};
  r.seed = 18446744073709551557ull;
  return r;
}

cv::Mat frame_image(int value, cv::Size size = {32, 24}) {
  cv::Mat image(size, CV_8UC3);
  cv::randu(image, value, value + 60);
  return image;
}

// Writes `frames` frames of a sequence (deterministic content from the key and index).
void write_sequence(const fs::path& root, const SequenceKey& key, int frames, bool commit = true) {
  SequenceWriter writer(root, key);
  for (int i = 0; i < frames; ++i) {
    FrameOutput frame;
    frame.index = i;
    cv::setRNGSeed(int(std::hash<std::string>{}(key.id()) % 1000) * 100 + i);
    frame.frame = frame_image(10 * i);
    frame.crop = frame_image(5 * i, {8, 8});
    frame.record.t = 0.1 * i;
    frame.record.box_detected = perception::ImageBox{1.0 + i, 2, 10, 8};
    frame.record.box_true = perception::ImageBox{1.0 + i, 2, 10, 10};
    frame.record.seed = 7;
    frame.blob_pixels = 60 + i;
    writer.write_frame(frame);
  }
  if (commit) writer.commit();
}

TEST(DatasetLayout, PathsFollowTheICubWorldLayouts) {
  SequenceKey hello;
  hello.mode = sim::ExplorationMode::robot;
  hello.split = "test";
  hello.category = "sodabottle";
  hello.instance = "sodabottle";
  const SequencePaths h = sequence_paths("out", hello);
  EXPECT_EQ(hello.id(), "robot/test/sodabottle");
  EXPECT_EQ(h.frames_dir, fs::path("out/frames/robot/test/sodabottle"));
  EXPECT_EQ(h.crops_dir, fs::path("out/crops/robot/test/sodabottle"));
  EXPECT_EQ(h.crop_name(7), "00007.png");
  EXPECT_EQ(h.manifest, fs::path("out/sequences/robot/test/sodabottle.jsonl"));

  const SequencePaths c = sequence_paths("out", categorization_key("mug3", "demonstrator"));
  EXPECT_EQ(c.crops_dir, fs::path("out/crops/demonstrator/mug"));
  EXPECT_EQ(c.crop_name(12), "mug3_00012.png");

  SequenceKey t;
  t.preset = DatasetPreset::transformations;
  t.set = "ROT2D";
  t.day = 2;
  t.category = "mug";
  t.instance = "mug3";
  t.first_frame_number = 5481;
  const SequencePaths p = sequence_paths("out", t);
  EXPECT_EQ(t.id(), "ROT2D/day2/mug/mug3");
  // The released tree: the part from the iCWT table, 8-digit running frame numbers.
  EXPECT_EQ(p.frames_dir, fs::path("out/part3/mug/mug3/ROT2D/day2/left"));
  EXPECT_EQ(p.right_frames_dir, fs::path("out/part3/mug/mug3/ROT2D/day2/right"));
  EXPECT_EQ(p.day_dir, fs::path("out/part3/mug/mug3/ROT2D/day2"));
  EXPECT_EQ(p.cropped_dir, fs::path("out/part3_cropped/mug/mug3/ROT2D/day2/left"));
  EXPECT_EQ(p.right_cropped_dir, fs::path("out/part3_cropped/mug/mug3/ROT2D/day2/right"));
  EXPECT_EQ(p.annotations_dir, fs::path("out/Annotations/mug/mug3/ROT2D/day2/left"));
  EXPECT_EQ(p.detection_images_dir, fs::path("out/Images/mug/mug3/ROT2D/day2/left"));
  EXPECT_EQ(p.frame_name(3), "00005484.jpg");
  EXPECT_EQ(p.crops_dir, fs::path("out/crops/ROT2D/day2/mug"));
  EXPECT_TRUE(p.released_tree());
  EXPECT_FALSE(c.released_tree());
  SequenceKey not_icwt = t;
  not_icwt.category = "car";  // the twin's own category, not one of the release's 20
  EXPECT_THROW(sequence_paths("out", not_icwt), Error);
  EXPECT_EQ(icwt_part_of("sprayer"), 4);
  EXPECT_EQ(icwt_part_of("bottle"), 0);

  SequenceKey bad = categorization_key("../evil");
  EXPECT_THROW(bad.id(), Error);
  bad.instance = "";
  EXPECT_THROW(sequence_paths("out", bad), Error);
  EXPECT_EQ(parse_preset("transformations"), DatasetPreset::transformations);
  try {
    parse_preset("imagenet");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "preset");
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
  }
}

TEST(ShardSpec, ShardsPartitionTheListAndTheirUnionIsAll) {
  for (int n : {1, 2, 3, 7}) {
    std::multiset<std::size_t> seen;
    for (int i = 0; i < n; ++i) {
      const ShardSpec shard = ShardSpec::parse(std::to_string(i) + "/" + std::to_string(n));
      EXPECT_EQ(shard.index, i);
      EXPECT_EQ(shard.count, n);
      for (std::size_t p : shard_positions(20, shard)) {
        EXPECT_TRUE(shard.owns(p));
        seen.insert(p);
      }
    }
    ASSERT_EQ(seen.size(), 20u) << n;
    for (std::size_t p = 0; p < 20; ++p) EXPECT_EQ(seen.count(p), 1u);
  }
  EXPECT_EQ(shard_positions(5, ShardSpec::parse("0/2")), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(shard_positions(5, ShardSpec::parse("1/2")), (std::vector<std::size_t>{1, 3}));
}

TEST(ShardSpec, BadSpecsAreUsageErrorsOnTheShardFlag) {
  for (const char* text :
       {"3/2", "2/2", "a/b", "1/0", "1", "", "-1/2", "1/2/3", " 1/2", "1/+2", "99999999999/3"}) {
    try {
      ShardSpec::parse(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.field().value_or(""), "shard") << text;
      EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
      EXPECT_NE(e.message().find(text), std::string::npos) << e.message();
    }
  }
}

TEST(ImgInfo, LinesHaveTheICubWorldTransformationsFormat) {
  ImgInfoLine line{"00012.jpg", 1.5, 1.4666666, perception::ImageBox{10.4, 20.6, 40.2, 30.0}, 812};
  EXPECT_EQ(format_img_info_line(line), "00012.jpg 1.500000 1.466667 31 36 812 10 21 40 30");
  const ImgInfoLine parsed = parse_img_info_line(format_img_info_line(line));
  EXPECT_EQ(parsed.name, "00012.jpg");
  EXPECT_EQ(parsed.box, (perception::ImageBox{10, 21, 40, 30}));
  EXPECT_EQ(parsed.blob_pixels, 812);
  EXPECT_NEAR(parsed.box_time, 1.466667, 1e-9);
  ImgInfoLine none{"00013.jpg", 2.0, 2.0, std::nullopt, 0};
  EXPECT_EQ(format_img_info_line(none), "00013.jpg 2.000000 2.000000 -1 -1 0 -1 -1 -1 -1");
  EXPECT_FALSE(parse_img_info_line(format_img_info_line(none)).box);
  EXPECT_THROW(parse_img_info_line("00013.jpg 2.0 2.0 1 2 3"), Error);
  EXPECT_THROW(parse_img_info_line("00013.jpg 2.0 2.0 1 2 3 4 5 6 7 extra"), Error);
  EXPECT_THROW(format_img_info_line({"a b.jpg", 0, 0, std::nullopt, 0}), Error);
}

TEST(Manifest, LinesRoundTripExactlyWithTheContractFields) {
  const ManifestRecord record = sample_record();
  const std::string line = manifest_line(record);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  for (const char* field :
       {"\"image\"", "\"crop\"", "\"t\"", "\"mode\":\"human\"", "\"split\"", "\"set\"",
        "\"category\"", "\"instance\"", "\"day\"", "\"box_detected\"", "\"box_true\":null",
        "\"iou\"", "\"visible_fraction\"", "\"joints\"", "\"camera_pose\"",
        "\"seed\":18446744073709551557"})
    EXPECT_NE(line.find(field), std::string::npos) << field << " in " << line;
  EXPECT_EQ(parse_manifest_line(line), record);
  ManifestRecord no_crop = record;
  no_crop.crop.clear();
  EXPECT_NE(manifest_line(no_crop).find("\"crop\":null"), std::string::npos);
  EXPECT_EQ(parse_manifest_line(manifest_line(no_crop)), no_crop);
}

// The error parse_manifest_line gives for `line` with `what` replaced by `by`.
Error error_of_line_with(const std::string& what, const std::string& by) {
  std::string line = manifest_line(sample_record());
  line.replace(line.find(what), what.size(), by);
  try {
    parse_manifest_line(line);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << line;
  return Error("no error");
}

TEST(Manifest, MalformedLinesNameTheField) {
  EXPECT_THROW(parse_manifest_line("not json"), Error);
  EXPECT_EQ(error_of_line_with("\"day\":2,", "").field().value_or(""), "manifest.day");
  EXPECT_EQ(error_of_line_with("[10.5,20.0,40.0,30.25]", "[1,2]").field().value_or(""),
            "manifest.box_detected");
  const Error bad_mode = error_of_line_with("\"mode\":\"human\"", "\"mode\":\"alien\"");
  EXPECT_EQ(bad_mode.field().value_or(""), "manifest.mode");
  EXPECT_EQ(bad_mode.kind(), Error::Kind::failure);  // a bad file, not a bad request
  EXPECT_NE(bad_mode.message().find("'alien'"), std::string::npos) << bad_mode.message();
}

TEST(Manifest, WholeNumberFieldsRefuseFractionsAndOutOfRangeNumbers) {
  // Read with a plain cast these were undefined behaviour (UBSan) or a wrapped-round value.
  for (const auto& [what, by, field] : std::vector<std::array<std::string, 3>>{
           {"\"seed\":18446744073709551557", "\"seed\":1.8446744073709552e19", "manifest.seed"},
           {"\"seed\":18446744073709551557", "\"seed\":-1", "manifest.seed"},
           {"\"day\":2,", "\"day\":1e300,", "manifest.day"},
           {"\"day\":2,", "\"day\":2.5,", "manifest.day"},
           {"\"day\":2,", "\"day\":4294967298,", "manifest.day"}}) {
    const Error error = error_of_line_with(what, by);
    EXPECT_EQ(error.field().value_or(""), field) << by;
    EXPECT_NE(error.message().find("whole number"), std::string::npos) << error.message();
  }
}

TEST_F(TempDir, SequenceWriterWritesImagesManifestAndImgInfo) {
  const SequenceKey key = categorization_key("mug1");
  EXPECT_EQ(sequence_state(dir_, key), SequenceState::absent);
  write_sequence(dir_, key, 4, /*commit=*/false);
  EXPECT_EQ(sequence_state(dir_, key), SequenceState::partial);
  write_sequence(dir_, key, 4);
  EXPECT_EQ(sequence_state(dir_, key), SequenceState::complete);
  const SequencePaths paths = sequence_paths(dir_, key);
  const auto records = read_manifest(paths.manifest);
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records[2].image, "frames/train/mug/mug1/00002.png");
  EXPECT_EQ(records[2].crop, "crops/train/mug/mug1_00002.png");
  EXPECT_EQ(records[2].category, "mug");
  EXPECT_NEAR(records[2].iou, 0.8, 1e-12);  // computed by the writer from the two boxes
  EXPECT_TRUE(fs::exists(dir_ / records[3].image));
  EXPECT_TRUE(fs::exists(dir_ / records[3].crop));
  std::istringstream info(read(paths.frames_dir / "img_info.txt"));
  std::string line;
  int lines = 0;
  while (std::getline(info, line)) {
    const ImgInfoLine parsed = parse_img_info_line(line);
    EXPECT_EQ(parsed.name, paths.frame_name(lines));
    EXPECT_EQ(parsed.blob_pixels, 60 + lines);
    ++lines;
  }
  EXPECT_EQ(lines, 4);
}

// The released tree, frame by frame: a frame with a blob in both eyes, one the left eye dropped,
// one without a blob. What each eye's img_info.txt, img_info_LR.txt, the annotation and the
// manifest say of them.
TEST_F(TempDir, ReleasedTreeWritesWhatEachEyeKeptAndSaysWhyTheRestIsMissing) {
  SequenceKey key;
  key.preset = DatasetPreset::transformations;
  key.set = "SCALE";
  key.split = "test";
  key.day = 6;
  key.category = "book";
  key.instance = "book1";
  key.first_frame_number = 5481;
  SequenceWriter writer(dir_, key);
  for (int i = 0; i < 3; ++i) {
    FrameOutput frame;
    frame.index = i;
    frame.frame = frame_image(10 * i, {320, 240});
    frame.right_frame = frame_image(10 * i + 1, {320, 240});
    frame.record.t = 0.1 * i;
    if (i < 2) {
      frame.record.box_detected = perception::ImageBox{100.0 + 2 * i, 60, 40, 30};
      frame.right_box = perception::ImageBox{90.0 + 2 * i, 60, 40, 30};
      frame.centroid = cv::Point2d(120, 74);
    }
    frame.record.box_true = perception::ImageBox{100, 60, 40, 30};
    frame.blob_pixels = 1000;
    frame.image_time = 1465201800.25 + 0.1 * i;
    frame.right_image_time = frame.image_time + 0.003;
    frame.box_time = frame.image_time - 0.02;
    frame.write_left = i != 1;
    writer.write_frame(frame);
  }
  writer.commit();
  const SequencePaths paths = sequence_paths(dir_, key);
  EXPECT_EQ(read(paths.frames_dir / "img_info.txt"),
            "00005481.jpg 1465201800.250000 1465201800.230000 120 74 1000 100 60 40 30\n");
  const std::string right = read(paths.right_frames_dir / "img_info.txt");
  EXPECT_NE(right.find("00005482.jpg 1465201800.353000"), std::string::npos) << right;
  EXPECT_EQ(std::count(right.begin(), right.end(), '\n'), 2);
  EXPECT_EQ(read(paths.day_dir / "img_info_LR.txt"),
            "00005481.jpg 1465201800.253000 1465201800.230000 110 75 "
            "00005481.jpg 1465201800.250000 1465201800.230000 120 74 1000 100 60 40 30\n");
  EXPECT_TRUE(fs::exists(paths.cropped_dir / "00005481.jpg"));
  EXPECT_FALSE(fs::exists(paths.cropped_dir / "00005482.jpg"));
  EXPECT_TRUE(fs::exists(paths.right_cropped_dir / "00005482.jpg"));
  EXPECT_EQ(fs::hard_link_count(paths.detection_images_dir / "00005481.jpg"), 2u);
  const std::string xml = read(paths.annotations_dir / "00005481.xml");
  for (const std::string part :
       {"<filename>00005481</filename>", "<name>book1</name>", "<category>book</category>",
        "<pose>SCALE</pose>", "<day>day6</day>", "<xmin>100</xmin>", "<xmax>140</xmax>",
        "<ymax>90</ymax>", "<width>320</width>", "<imgtstamp>1465201800.250000</imgtstamp>"})
    EXPECT_NE(xml.find(part), std::string::npos) << part << " in\n" << xml;
  const auto records = read_manifest(paths.manifest);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].image, "part1/book/book1/SCALE/day6/left/00005481.jpg");
  EXPECT_EQ(records[0].right_image, "part1/book/book1/SCALE/day6/right/00005481.jpg");
  EXPECT_EQ(records[0].not_written, "");
  EXPECT_EQ(records[1].image, "");
  EXPECT_EQ(records[1].not_written, "dropped by the left eye");
  EXPECT_EQ(records[2].right_image, "");
  EXPECT_EQ(records[2].not_written, "no blob");
  // Every file the sequence wrote is in its record: a verify finds nothing extra.
  const SequenceRecord record = read_sequence_record(paths.manifest);
  ASSERT_TRUE(record.files.has_value());
  std::set<std::string> listed;
  for (const RecordedFile& f : *record.files) listed.insert(f.path);
  for (const auto& entry : fs::recursive_directory_iterator(dir_))
    if (entry.is_regular_file() && !entry.path().string().ends_with(".jsonl")) {
      EXPECT_TRUE(listed.count(fs::relative(entry.path(), dir_).string())) << entry.path();
    }
}

// A killed run: sequence A complete, B half-written (with a stray temporary of an atomic
// write), C never started. Resuming skips A, redoes B, does C: complete, no duplicates, A's files
// untouched.
TEST_F(TempDir, ResumeAfterAKilledRunRedoesPartialSequencesOnly) {
  const std::vector<SequenceKey> keys = {categorization_key("mug1"), categorization_key("mug2"),
                                         categorization_key("mug3")};
  write_sequence(dir_, keys[0], 3);
  write_sequence(dir_, keys[1], 5, /*commit=*/false);
  write_file_atomically(dir_ / "crops/train/mug/.mug2_00009.png.tmp-killed", std::string_view("x"));
  const auto a_time = fs::last_write_time(dir_ / "crops/train/mug/mug1_00000.png");

  int redone = 0;
  for (const SequenceKey& key : keys) {
    if (sequence_state(dir_, key) == SequenceState::complete) continue;
    write_sequence(dir_, key, 3);
    ++redone;
  }
  EXPECT_EQ(redone, 2);
  EXPECT_EQ(fs::last_write_time(dir_ / "crops/train/mug/mug1_00000.png"), a_time);

  const AssembledManifest assembled = assemble_manifest(dir_, keys, dir_ / "manifest.jsonl");
  EXPECT_EQ(assembled.sequences, 3u);
  EXPECT_TRUE(assembled.missing.empty());
  EXPECT_EQ(assembled.lines, 9u);
  const auto records = read_manifest(dir_ / "manifest.jsonl");
  ASSERT_EQ(records.size(), 9u);
  std::set<std::string> images, crops;
  for (const auto& r : records) {
    images.insert(r.image);
    crops.insert(r.crop);
  }
  EXPECT_EQ(images.size(), 9u);
  EXPECT_EQ(crops.size(), 9u);
  std::size_t crop_files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "crops/train/mug")) {
    ++crop_files;
    EXPECT_TRUE(crops.count("crops/train/mug/" + entry.path().filename().string())) << entry.path();
  }
  EXPECT_EQ(crop_files, 9u);  // mug2's frames 3, 4 and the stray temporary are gone
  EXPECT_FALSE(fs::exists(dir_ / "frames/train/mug/mug2/00004.png"));
}

TEST_F(TempDir, ShardedRunsUnionToTheUnshardedRun) {
  std::vector<SequenceKey> keys;
  for (const char* set : {"train", "robot"})
    for (const char* instance : {"mug1", "mug2", "mug3"})
      keys.push_back(categorization_key(instance, set));
  const fs::path full = dir_ / "full", sharded = dir_ / "sharded";
  for (const auto& key : keys) write_sequence(full, key, 2);
  for (const char* spec : {"1/2", "0/2"})  // any order
    for (std::size_t p : shard_positions(keys.size(), ShardSpec::parse(spec)))
      write_sequence(sharded, keys[p], 2);
  assemble_manifest(full, keys, full / "manifest.jsonl");
  const AssembledManifest union_manifest =
      assemble_manifest(sharded, keys, sharded / "manifest.jsonl");
  EXPECT_EQ(union_manifest.lines, 12u);
  EXPECT_EQ(read(full / "manifest.jsonl"), read(sharded / "manifest.jsonl"));
  for (const auto& r : read_manifest(full / "manifest.jsonl")) {
    EXPECT_EQ(read(full / r.image), read(sharded / r.image)) << r.image;
    EXPECT_EQ(read(full / r.crop), read(sharded / r.crop)) << r.crop;
  }
  // One shard alone: the assembled manifest says what is missing.
  const fs::path half = dir_ / "half";
  for (std::size_t p : shard_positions(keys.size(), ShardSpec::parse("0/2")))
    write_sequence(half, keys[p], 2);
  const AssembledManifest partial = assemble_manifest(half, keys, half / "manifest.jsonl");
  EXPECT_EQ(partial.sequences, 3u);
  EXPECT_EQ(partial.missing, (std::vector<std::string>{keys[1].id(), keys[3].id(), keys[5].id()}));
}

TEST(ProgressReporter, ReportsRateAndEtaThrottledByTheInterval) {
  double now = 100.0;
  std::vector<ProgressReport> reports;
  ProgressReporter progress(
      100, [&](const ProgressReport& r) { reports.push_back(r); }, 1.0, [&] { return now; });
  progress.skip(20);  // already on disk (resume): done, but not in the rate
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].done, 20u);
  EXPECT_EQ(reports[0].eta_s, -1.0);
  for (int i = 0; i < 40; ++i) {
    now += 0.125;  // exact in binary
    progress.advance();
  }
  // Calls at most once per second: at t = 101, 102, 103, 104, 105 (+ the first).
  EXPECT_EQ(reports.size(), 6u);
  const ProgressReport last = progress.report();
  EXPECT_EQ(last.done, 60u);
  EXPECT_NEAR(last.elapsed_s, 5.0, 1e-9);
  EXPECT_NEAR(last.rate_per_s, 8.0, 1e-9);
  EXPECT_NEAR(last.eta_s, 5.0, 1e-9);
  EXPECT_EQ(reports.back().done, 60u);
  progress.finish();
  progress.finish();
  EXPECT_EQ(reports.size(), 7u);
  EXPECT_TRUE(reports.back().finished);
}

}  // namespace
}  // namespace icub::datasets
