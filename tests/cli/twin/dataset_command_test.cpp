// `icub-twin dataset verify DIR` on a tiny real dataset (shard 0 of 28: one sequence of two
// frames): the shard passes, a byte changed without changing the size is found by the checksum
// (not by --sizes-only), a deleted frame by both; the whole plan lists the other shards'
// sequences as pending; a folder that is not a dataset is a usage error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/run_command.hpp"

namespace {
namespace fs = std::filesystem;
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;

TEST(DatasetVerifyCommand, FindsDamagedSequencesByChecksumOrSize) {
  const fs::path root =
      fs::temp_directory_path() / ("icub-dataset-verify-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const auto generated = run_command(
      cli + " generate --preset hello-icubworld --frames 2 --shard 0/28 --out " + root.string());
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const std::string verify = cli + " dataset verify --shard 0/28 " + root.string();

  const auto sound = run_command(verify);
  EXPECT_EQ(sound.exit_code, 0) << sound.err;
  EXPECT_NE(sound.out.find("1 complete sequences checked (sizes and checksums): 0 damaged, 0 "
                           "pending, 0 extra files, manifest and summary consistent"),
            std::string::npos)
      << sound.out;

  const fs::path frame = root / "frames/human/train/bananas/00000.png";
  std::string bytes = icub::testing::read_text_file(frame.string());
  bytes[bytes.size() / 2] ^= 0x01;
  std::ofstream(frame, std::ios::binary | std::ios::trunc) << bytes;
  const auto corrupted = run_command(verify);
  EXPECT_EQ(corrupted.exit_code, 1) << corrupted.err;
  EXPECT_NE(corrupted.out.find("damaged: human/train/bananas (frames/human/train/bananas/"
                               "00000.png: checksum "),
            std::string::npos)
      << corrupted.out;
  EXPECT_NE(corrupted.err.find("the dataset is not whole: 1 damaged; run the same generate"),
            std::string::npos)
      << corrupted.err;
  EXPECT_EQ(run_command(verify + " --sizes-only").exit_code, 0);

  fs::remove(root / "frames/human/train/bananas/00001.png");
  const auto deleted = run_command(verify + " --sizes-only");
  EXPECT_EQ(deleted.exit_code, 1) << deleted.err;
  EXPECT_NE(deleted.out.find("frames/human/train/bananas/00001.png: No such file or directory"),
            std::string::npos)
      << deleted.out;

  // The whole plan: the 27 sequences of the other shards are pending.
  const auto whole = run_command(cli + " dataset verify " + root.string());
  EXPECT_EQ(whole.exit_code, 1);
  EXPECT_NE(whole.out.find("pending: human/train/bottle (not started)"), std::string::npos)
      << whole.out;
  EXPECT_NE(whole.err.find("27 pending"), std::string::npos) << whole.err;

  EXPECT_EQ(run_command(cli + " dataset verify " + (root / "frames").string()).exit_code, 2);
  fs::remove_all(root);
}

// A merge that fails while writing (here a file-size limit: the write fails as on a full disk)
// is one line naming the file, leaves no temporary and no record behind, and the next merge
// completes what it began.
TEST(DatasetMergeCommand, AWriteFailureLosesNothingAndTheMergeResumes) {
  const fs::path root =
      fs::temp_directory_path() / ("icub-dataset-merge-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path shard = root / "shard", out = root / "out";
  const auto generated = run_command(cli + " -q generate --preset hello-icubworld --frames 2 " +
                                     "--shard 0/28 --out " + shard.string());
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const std::string merge = cli + " dataset merge --copy " + out.string() + " " + shard.string();

  // SIGXFSZ ignored: a write past the limit then fails with EFBIG instead of killing the process.
  const auto failed = run_command("sh -c \"trap '' XFSZ; ulimit -f 4; exec " + merge + "\"");
  EXPECT_EQ(failed.exit_code, 1) << failed.err;
  EXPECT_NE(failed.err.find(out.string() + "/frames/human/train/bananas/"), std::string::npos)
      << failed.err;
  EXPECT_NE(failed.err.find("File too large"), std::string::npos) << failed.err;
  EXPECT_EQ(std::count(failed.err.begin(), failed.err.end(), '\n'), 1) << failed.err;
  for (const auto& entry : fs::recursive_directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  EXPECT_FALSE(fs::exists(out / "sequences/human/train/bananas.jsonl"));

  const auto resumed = run_command(merge);
  EXPECT_EQ(resumed.exit_code, 1);  // the other 27 sequences are in no shard
  EXPECT_NE(resumed.err.find("27 planned sequences are in no shard yet"), std::string::npos)
      << resumed.err;
  EXPECT_NE(resumed.out.find("merged 1 sequences"), std::string::npos) << resumed.out;
  for (const char* file : {"sequences/human/train/bananas.jsonl",
                           "frames/human/train/bananas/00001.png", "generator.json"})
    EXPECT_EQ(icub::testing::read_text_file((out / file).string()),
              icub::testing::read_text_file((shard / file).string()))
        << file;
  fs::remove_all(root);
}

}  // namespace
