// `dataset merge` and the whole-plan `dataset verify`, against the fake sessions: shards written
// to their own directories merge into the bytes of one whole-plan run, and a merge cut short
// resumes; shards of another seed, two shards of one index, a truncated file and a record without
// its files are each an error naming the path that leaves OUT untouched; verify finds pending,
// damaged, extra and inconsistent parts.
#include "datasets/dataset_merge.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <sstream>

#include "common/error.hpp"
#include "datasets/dataset_verification.hpp"
#include "datasets/sequence_record.hpp"
#include "support/dataset_files.hpp"
#include "support/fake_exploration_session.hpp"

namespace icub::datasets {
namespace {
namespace fs = std::filesystem;
using testing_support::FakeFactory;

std::string read(const fs::path& path) {
  return icub::testing::read_bytes(path);
}
std::map<std::string, std::string> tree(const fs::path& root) {
  return icub::testing::dataset_files(root);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class MergeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("icub-merge-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  GeneratorOptions options(const std::string& name, ShardSpec shard = {}) const {
    GeneratorOptions o;
    o.preset = DatasetPreset::hello_icubworld;
    o.out = dir_ / name;
    o.seed = 5;
    o.frames = 2;
    o.width = 64;
    o.height = 48;
    o.shard = shard;
    return o;
  }
  // Shards 0..n-1 of the plan, each in its own directory shard-I.
  std::vector<fs::path> shards(int n, std::uint64_t seed = 5) const {
    std::vector<fs::path> roots;
    for (int i = 0; i < n; ++i) {
      GeneratorOptions o = options("shard-" + std::to_string(i), ShardSpec{i, n});
      o.seed = seed;
      generate_dataset(o, FakeFactory{}.factory());
      roots.push_back(o.out);
    }
    return roots;
  }
  MergeOptions merge_options(const std::vector<fs::path>& roots,
                             const std::string& out = "out") const {
    MergeOptions o;
    o.out = dir_ / out;
    o.shards = roots;
    return o;
  }
  std::string merge_error(const std::vector<fs::path>& roots, const std::string& out = "out") {
    try {
      merge_datasets(merge_options(roots, out));
    } catch (const Error& e) {
      return e.what();
    }
    return "merged";
  }
  fs::path dir_;
};

TEST_F(MergeTest, ShardsInTheirOwnDirectoriesMergeIntoTheBytesOfOneRun) {
  const GeneratorOptions whole = options("whole");
  generate_dataset(whole, FakeFactory{}.factory());
  const MergeResult result = merge_datasets(merge_options(shards(3)));
  EXPECT_EQ(result.sequences_placed, 28u);
  std::size_t listed = 0;
  for (const PlannedSequence& sequence : plan_dataset(whole).sequences)
    listed += read_sequence_record(sequence_paths(whole.out, sequence.key).manifest).files->size();
  EXPECT_EQ(result.files_linked + result.files_copied, listed);
  ASSERT_TRUE(result.dataset.has_value());
  EXPECT_EQ(result.dataset->summary.frames, 28u * 2);
  EXPECT_TRUE(tree(dir_ / "out") == tree(whole.out)) << "merged files differ from one run";
  const VerificationReport report = verify_dataset(dir_ / "out", FileCheck::checksum);
  EXPECT_TRUE(report.ok()) << (report.inconsistent.empty() ? "" : report.inconsistent.front());
  EXPECT_EQ(report.checked, 28u);
}

TEST_F(MergeTest, AMergeOfSomeShardsListsTheMissingAndResumesWithTheRest) {
  const std::vector<fs::path> roots = shards(2);
  const MergeResult first = merge_datasets(merge_options({roots[0]}));
  EXPECT_EQ(first.sequences_placed, 14u);
  ASSERT_EQ(first.missing.size(), 14u);
  EXPECT_TRUE(contains(first.missing.front(), "(in no shard)")) << first.missing.front();
  EXPECT_FALSE(first.dataset.has_value());
  const VerificationReport pending = verify_dataset(dir_ / "out", FileCheck::size);
  EXPECT_EQ(pending.pending.size(), 14u);
  EXPECT_TRUE(pending.extra.empty()) << pending.extra.front();
  EXPECT_TRUE(pending.inconsistent.empty());  // not checked while sequences are pending

  const MergeResult second = merge_datasets(merge_options(roots));
  EXPECT_EQ(second.sequences_already, 14u);
  EXPECT_EQ(second.sequences_placed, 14u);
  EXPECT_TRUE(second.missing.empty());
  EXPECT_TRUE(verify_dataset(dir_ / "out", FileCheck::checksum).ok());
}

TEST_F(MergeTest, ShardsOfAnotherSeedOrOfOneIndexAreRefusedNamingThem) {
  const std::vector<fs::path> roots = shards(2);
  GeneratorOptions other = options("other-seed", ShardSpec{1, 2});
  other.seed = 6;
  generate_dataset(other, FakeFactory{}.factory());
  const std::string seed = merge_error({roots[0], other.out});
  EXPECT_TRUE(contains(seed, "other-seed' was generated with seed=6, not 5")) << seed;

  fs::copy(roots[0], dir_ / "copy-of-0", fs::copy_options::recursive);
  const std::string twice = merge_error({roots[0], dir_ / "copy-of-0"});
  EXPECT_TRUE(contains(twice, "is complete in both")) << twice;
  EXPECT_TRUE(contains(twice, "two shards with the same index")) << twice;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "sequences")) << "something was placed";
}

TEST_F(MergeTest, ATruncatedFileOrARecordWithoutFilesIsRefusedAndNothingIsPlaced) {
  const std::vector<fs::path> roots = shards(2);
  GeneratorOptions second = options("plan", ShardSpec{1, 2});
  const DatasetPlan plan = plan_dataset(second);
  const PlannedSequence& sequence = plan.sequences[plan.shard[0]];
  const SequencePaths paths = sequence_paths(roots[1], sequence.key);
  const fs::path frame = paths.frames_dir / paths.frame_name(1);
  ASSERT_TRUE(fs::exists(frame)) << frame;
  fs::resize_file(frame, fs::file_size(frame) / 2);
  const std::string truncated = merge_error(roots);
  EXPECT_TRUE(contains(truncated, "shard-1': sequence " + sequence.key.id() + " is damaged"))
      << truncated;
  EXPECT_TRUE(contains(truncated, frame.lexically_relative(roots[1]).string())) << truncated;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "sequences")) << "something was placed";

  // Shard 0's first record without its last line (the file list).
  const fs::path record =
      sequence_paths(roots[0], plan_dataset(options("plan")).sequences[0].key).manifest;
  ASSERT_TRUE(fs::exists(record)) << record;
  std::string text = read(record);
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(record, std::ios::binary | std::ios::trunc) << text;
  const std::string without_files = merge_error(roots);
  EXPECT_TRUE(contains(without_files, "no file list")) << without_files;
}

// A record is read by verify and merge, which stat, read and link what it lists: a file list
// pointing outside the dataset makes the sequence damaged, and nothing outside is touched.
TEST_F(MergeTest, ARecordListingAPathOutsideTheDatasetIsDamaged) {
  const std::vector<fs::path> roots = shards(2);
  const fs::path record =
      sequence_paths(roots[0], plan_dataset(options("plan")).sequences[0].key).manifest;
  std::string text = read(record);
  const auto at = text.rfind("\"path\":\"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 8, "../../");
  std::ofstream(record, std::ios::binary | std::ios::trunc) << text;
  const VerificationReport report = verify_dataset(roots[0], FileCheck::size, ShardSpec{0, 2});
  ASSERT_EQ(report.damaged.size(), 1u);
  EXPECT_TRUE(contains(report.damaged[0], "is not a path inside the dataset")) << report.damaged[0];
  const std::string refused = merge_error(roots);
  EXPECT_TRUE(contains(refused, "is not a path inside the dataset")) << refused;
}

TEST_F(MergeTest, VerifyFindsExtraFilesAStrayRecordAndAStaleManifest) {
  const GeneratorOptions whole = options("whole");
  generate_dataset(whole, FakeFactory{}.factory());
  ASSERT_TRUE(verify_dataset(whole.out, FileCheck::checksum).ok());
  std::ofstream(whole.out / "frames/human/train/bananas/stray.png") << "x";
  fs::create_directories(whole.out / "sequences/human/train");
  std::ofstream(whole.out / "sequences/human/train/unplanned.jsonl") << "";
  const fs::path manifest = whole.out / "manifest.jsonl";
  std::string text = read(manifest);
  text.erase(text.rfind('\n', text.size() - 2) + 1);  // drop the last line
  std::ofstream(manifest, std::ios::binary | std::ios::trunc) << text;
  const VerificationReport report = verify_dataset(whole.out, FileCheck::size);
  ASSERT_EQ(report.extra.size(), 2u);
  EXPECT_EQ(report.extra[0], "frames/human/train/bananas/stray.png");
  EXPECT_TRUE(contains(report.extra[1], "unplanned.jsonl (not a sequence of the plan)"));
  ASSERT_EQ(report.inconsistent.size(), 1u);
  EXPECT_TRUE(contains(report.inconsistent[0], "manifest.jsonl is not the assembly"));

  std::ofstream(whole.out / "summary.json") << R"({"frames": 3})";
  const VerificationReport summary = verify_dataset(whole.out, FileCheck::size);
  ASSERT_EQ(summary.inconsistent.size(), 2u);
  EXPECT_TRUE(
      contains(summary.inconsistent[1], "summary.json counts 3 frames, the records hold 56"));
}

}  // namespace
}  // namespace icub::datasets
