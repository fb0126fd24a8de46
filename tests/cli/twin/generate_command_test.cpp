// `icub-twin generate` end to end: bad flags are usage errors naming the flag, --dry-run writes
// nothing, a tiny real run (the twin's sessions, 3 frames per sequence) writes the iCubWorld
// layout (byte-identical with 1 and 2 jobs) that `icub-twin evaluate`'s image-folder loader reads,
// resume skips it, and a file-size limit ("disk full") is a clear error that leaves no temporary or
// half-written file; --resume redoes a damaged sequence saying so, refuses other inputs, and one
// writer at a time holds the output directory.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "datasets/dataset_layout.hpp"
#include "datasets/dataset_writer.hpp"
#include "recognition/dataset.hpp"
#include "support/run_command.hpp"

namespace {
namespace fs = std::filesystem;
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;

class GenerateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("icub-generate-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

void expect_usage_error(const std::string& flags, const std::string& flag) {
  const auto r = run_command(cli + " generate " + flags);
  EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.err;
  EXPECT_NE(r.err.find(flag), std::string::npos) << flags << "\n" << r.err;
}

TEST_F(GenerateCommand, BadFlagsAreUsageErrorsNamingTheFlag) {
  const std::string o = " --out " + out("bad");
  expect_usage_error("--preset hello" + o, "--preset");
  expect_usage_error("--preset categorization --resolution 320by240" + o, "--resolution");
  expect_usage_error("--preset categorization --resolution 0x240" + o, "--resolution");
  expect_usage_error("--preset categorization --resolution 8x6" + o, "--resolution");
  expect_usage_error("--preset transformations --shard 3/2" + o, "--shard");
  expect_usage_error("--preset transformations --shard 1" + o, "--shard");
  expect_usage_error("--preset transformations --shard -1/4" + o, "--shard");
  expect_usage_error("--preset hello-icubworld --frames -3" + o, "--frames");
  expect_usage_error("--preset hello-icubworld --jobs 0" + o, "--jobs");
  expect_usage_error("--preset hello-icubworld", "--out");
  EXPECT_FALSE(fs::exists(out("bad")));
  const auto help = run_command(cli + " generate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("img_info.txt"), std::string::npos);
  EXPECT_NE(help.out.find("--resume"), std::string::npos);
  EXPECT_NE(help.out.find("--verify"), std::string::npos);
}

TEST_F(GenerateCommand, GeneratorWorkerRunByHandSaysWhatStartsIt) {
  const auto r = run_command(cli + " generator-worker");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("started by `generate --jobs N`"), std::string::npos) << r.err;
  EXPECT_EQ(run_command(cli + " --help").out.find("generator-worker"), std::string::npos);
}

TEST_F(GenerateCommand, DryRunPrintsThePlanAndWritesNothing) {
  const auto r = run_command(cli + " generate --preset categorization --dry-run --out " +
                             out("dry") + " --shard 1/2 --frames 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("130 sequences of 20 frames at 640x480"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total: 1300 frames in 65 sequences"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("categorization/mug/mug4"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out("dry")));
}

TEST_F(GenerateCommand, TinyRealRunWritesALayoutThatEvaluateReads) {
  // --shard 0/7 of hello-icubworld: the first object in both modes and splits (4 sequences).
  const std::string args =
      " generate --preset hello-icubworld --frames 3 --shard 0/7 --out " + out("hello");
  const auto r = run_command(cli + args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("frames/s"), std::string::npos) << r.err;  // the progress bar
  EXPECT_NE(r.out.find("detector IoU over"), std::string::npos) << r.out;

  const fs::path root = out("hello");
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(root / "summary.json"));
  EXPECT_EQ(summary.at("frames").get<int>(), 12);
  EXPECT_TRUE(summary.contains("frames_per_s"));
  EXPECT_TRUE(summary.contains("human_iou_ge_0_5_fraction"));
  EXPECT_TRUE(summary.at("robot_box_contains_centre_fraction").is_number());
  const auto records = icub::datasets::read_manifest(root / "manifest.jsonl");
  ASSERT_EQ(records.size(), 12u);
  for (const auto& record : records) {
    EXPECT_TRUE(fs::exists(root / record.image)) << record.image;
    EXPECT_EQ(record.instance, "bananas");
    EXPECT_FALSE(record.joints.empty());
  }

  std::ifstream info(root / "frames/robot/train/bananas/img_info.txt");
  std::string line;
  int lines = 0;
  while (std::getline(info, line)) {
    const icub::datasets::ImgInfoLine parsed = icub::datasets::parse_img_info_line(line);
    char name[16];
    std::snprintf(name, sizeof name, "%05d.png", lines);
    EXPECT_EQ(parsed.name, name);
    ++lines;
  }
  EXPECT_EQ(lines, 3);

  // The robot-mode crop root is an image-folder dataset as `evaluate` loads it.
  const auto folder = icub::recognition::scan_image_folder((root / "crops/robot/train").string());
  EXPECT_EQ(folder.class_names, std::vector<std::string>{"bananas"});
  const auto images = icub::recognition::load_images(folder, 1);
  ASSERT_EQ(images.size(), 3u);
  EXPECT_EQ(images[0].size(), cv::Size(160, 160));

  // The same run again with two jobs (each its own twin and GL context): the same bytes.
  const auto again = run_command(
      cli + " generate --preset hello-icubworld --frames 3 --shard 0/7 --jobs 2 --out " +
      out("again"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  for (const char* file :
       {"manifest.jsonl", "frames/human/test/bananas/00002.png",
        "frames/robot/train/bananas/img_info.txt", "crops/robot/test/bananas/00001.png"})
    EXPECT_EQ(icub::testing::read_text_file((root / file).string()),
              icub::testing::read_text_file((dir_ / "again" / file).string()))
        << file;

  // Resuming the finished run redoes nothing and keeps the same manifest.
  const std::string manifest_before = icub::testing::read_text_file((root / "manifest.jsonl"));
  const auto resumed = run_command(cli + args + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("generated 0 frames (0 sequences, 4 already complete)"),
            std::string::npos)
      << resumed.out;
  EXPECT_EQ(icub::testing::read_text_file((root / "manifest.jsonl")), manifest_before);
}

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST_F(GenerateCommand, ResumeRedoesDamagedSequencesRefusesOtherInputsAndASecondWriter) {
  // One sequence of two frames.
  const fs::path root = out("one");
  const std::string args =
      " generate --preset hello-icubworld --frames 2 --shard 0/28 --out " + root.string();
  const auto first = run_command(cli + args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string manifest = icub::testing::read_text_file((root / "manifest.jsonl").string());
  const std::string id = "human/train/bananas";
  const fs::path record = root / "sequences" / (id + ".jsonl");
  ASSERT_TRUE(fs::exists(record));

  // A truncated record: redone, said once, the manifest as it was.
  fs::resize_file(record, fs::file_size(record) / 2);
  const auto truncated = run_command(cli + args + " --resume");
  ASSERT_EQ(truncated.exit_code, 0) << truncated.err;
  EXPECT_EQ(occurrences(truncated.err, "resume: sequence " + id + " is damaged (sequences/" + id +
                                           ".jsonl: line "),
            1u)
      << truncated.err;
  EXPECT_EQ(occurrences(truncated.err, "; generating it again\n"), 1u) << truncated.err;
  EXPECT_EQ(icub::testing::read_text_file((root / "manifest.jsonl").string()), manifest);

  // A corrupted byte of the same size: only --verify sees it.
  const fs::path frame = root / "frames/human/train/bananas/00001.png";
  std::string bytes = icub::testing::read_text_file(frame.string());
  bytes[bytes.size() / 2] ^= 0x01;
  std::ofstream(frame, std::ios::binary | std::ios::trunc) << bytes;
  const auto sizes = run_command(cli + args + " --resume");
  ASSERT_EQ(sizes.exit_code, 0) << sizes.err;
  EXPECT_EQ(sizes.err.find("is damaged"), std::string::npos) << sizes.err;
  const auto verified = run_command(cli + args + " --resume --verify");
  ASSERT_EQ(verified.exit_code, 0) << verified.err;
  EXPECT_NE(verified.err.find("frames/human/train/bananas/00001.png: checksum "), std::string::npos)
      << verified.err;

  // Another seed is a usage error naming it.
  const auto seed = run_command(cli + args + " --resume --seed 2");
  EXPECT_EQ(seed.exit_code, 2) << seed.err;
  EXPECT_NE(seed.err.find("--resume: the dataset in " + root.string() +
                          " was generated with seed=1, not 2"),
            std::string::npos)
      << seed.err;

  // A second writer is refused at once, naming the holder's pid; then the directory is free.
  const fs::path lock = root / ".lock-shard-0-of-28";  // this shard's lock
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid());
  ASSERT_EQ(::write(fd, pid.data(), pid.size()), ssize_t(pid.size()));
  const auto locked = run_command(cli + args + " --resume");
  EXPECT_EQ(locked.exit_code, 1) << locked.err;
  EXPECT_NE(
      locked.err.find("another icub-twin generate (pid " + pid + ") is writing " + root.string()),
      std::string::npos)
      << locked.err;
  ::close(fd);
  const auto unlocked = run_command(cli + args + " --resume");
  EXPECT_EQ(unlocked.exit_code, 0) << unlocked.err;
  EXPECT_FALSE(fs::exists(lock));
}

TEST_F(GenerateCommand, UnwritableOrFullDiskIsAClearErrorWithoutPartialFiles) {
  std::ofstream(dir_ / "a-file") << "x";
  const auto blocked = run_command(cli + " generate --preset hello-icubworld --frames 1 --out " +
                                   (dir_ / "a-file" / "data").string());
  EXPECT_EQ(blocked.exit_code, 2) << blocked.err;  // refused up front, as a path flag
  EXPECT_NE(blocked.err.find("a-file/data"), std::string::npos) << blocked.err;

  // A 32 kB file-size limit (64 blocks of 512 bytes in dash) stands in for a full disk: the first
  // full frame (~130 kB) fails with EFBIG. SIGXFSZ is ignored so that the write returns the error
  // instead of killing the process.
  const fs::path root = out("full");
  const auto full = run_command("sh -c \"trap '' XFSZ; ulimit -f 64; exec " + cli +
                                " generate --preset hello-icubworld --frames 2 --shard 0/28 "
                                "--out " +
                                root.string() + "\"");
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("File too large"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find(root.string()), std::string::npos) << full.err;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << entry.path();
    if (entry.path().extension() == ".png") {
      EXPECT_FALSE(cv::imread(entry.path().string()).empty()) << entry.path();
    }
  }
  EXPECT_FALSE(fs::exists(root / "manifest.jsonl"));
}

}  // namespace
