// Datasets that verify themselves, against the fake sessions: --resume redoes a sequence whose
// record is cut short or whose files are missing, emptied or (with verify) corrupted, and says so
// in one notice; a bad record at assembly names its file and line and leaves manifest.jsonl as it
// was; generator.json refuses another seed, frame count or scene; the lock on DIR refuses a
// second writer and is released after an error.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/fnv1a.hpp"
#include "datasets/dataset_generator.hpp"
#include "datasets/dataset_lock.hpp"
#include "datasets/sequence_record.hpp"
#include "support/fake_exploration_session.hpp"

namespace icub::datasets {
namespace {
namespace fs = std::filesystem;
using testing_support::FakeFactory;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class VerificationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("icub-verification-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    options_.preset = DatasetPreset::hello_icubworld;
    options_.out = dir_ / "data";
    options_.seed = 7;
    options_.frames = 3;
    options_.width = 64;
    options_.height = 48;
    options_.shard = ShardSpec{0, 14};  // positions 0 and 14: two sequences
    options_.notice = [this](const std::string& line) { notices_.push_back(line); };
    generate_dataset(options_, FakeFactory{}.factory());
    manifest_ = read(options_.out / "manifest.jsonl");
    const DatasetPlan plan = plan_dataset(options_);
    first_ = plan.sequences[0].key;
    other_shard_ = plan.sequences[1].key;
    paths_ = sequence_paths(options_.out, first_);
    options_.resume = true;
  }
  void TearDown() override { fs::remove_all(dir_); }

  GeneratorResult resume() {
    notices_.clear();
    return generate_dataset(options_, FakeFactory{}.factory());
  }
  // The one notice of a resume that redid the first sequence, and the dataset as before.
  void expect_first_sequence_redone(const GeneratorResult& r, const std::string& reason) {
    EXPECT_EQ(r.summary.sequences_generated, 1u);
    EXPECT_EQ(r.summary.sequences_skipped, 1u);
    EXPECT_EQ(r.summary.sequences_damaged, std::vector<std::string>{first_.id()});
    ASSERT_EQ(notices_.size(), 1u);
    EXPECT_TRUE(notices_[0].starts_with("resume: sequence " + first_.id() + " is damaged ("))
        << notices_[0];
    EXPECT_TRUE(contains(notices_[0], reason)) << notices_[0];
    EXPECT_TRUE(notices_[0].ends_with("); generating it again")) << notices_[0];
    EXPECT_EQ(read(options_.out / "manifest.jsonl"), manifest_);
    EXPECT_FALSE(sequence_damage(options_.out, first_, 3, FileCheck::checksum).has_value());
  }

  fs::path dir_;
  GeneratorOptions options_;
  std::vector<std::string> notices_;
  std::string manifest_;
  SequenceKey first_, other_shard_;
  SequencePaths paths_;
};

TEST(SequenceRecord, AFileListWithFractionalOrNegativeCountsIsAnErrorNamingTheLine) {
  // Read with a plain cast these were undefined behaviour (UBSan) or a wrapped-round count.
  const fs::path path = fs::path(::testing::TempDir()) / "fractional_record.jsonl";
  for (const std::string list :
       {R"({"sequence_files":[{"bytes":1e300,"fnv1a64":"00000000000000ff","path":"a.png"}],)"
        R"("sequence_frames":0})",
        R"({"sequence_files":[],"sequence_frames":-1})",
        R"({"sequence_files":[],"sequence_frames":2.5})"}) {
    write(path, list + "\n");
    try {
      read_sequence_record(path);
      ADD_FAILURE() << "no error for " << list;
    } catch (const Error& e) {
      EXPECT_EQ(e.line().value_or(0), 1) << list;
      EXPECT_TRUE(contains(e.message(), "whole number")) << e.message();
    }
  }
  fs::remove(path);
}

TEST_F(VerificationTest, ARecordListsEveryFileWithItsSizeAndChecksum) {
  const SequenceRecord record = read_sequence_record(paths_.manifest);
  EXPECT_EQ(record.manifest_lines.size(), 3u);
  EXPECT_EQ(record.frames, 3u);
  ASSERT_TRUE(record.files.has_value());
  ASSERT_EQ(record.files->size(), 7u);  // 3 frames, 3 crops, img_info.txt
  for (const RecordedFile& file : *record.files) {
    const std::string bytes = read(options_.out / file.path);
    EXPECT_EQ(file.bytes, bytes.size()) << file.path;
    EXPECT_EQ(file.fnv1a64, fnv1a64(bytes)) << file.path;
  }
  EXPECT_EQ(record.files->back().path,
            (paths_.frames_dir / "img_info.txt").lexically_relative(options_.out).generic_string());
  EXPECT_EQ(fnv1a64(std::string_view("a")), 0xaf63dc4c8601ec8cull);  // the FNV-1a 64 test vector
  // The assembled manifest has the frame lines only.
  EXPECT_FALSE(contains(manifest_, "sequence_files"));
  EXPECT_EQ(std::count(manifest_.begin(), manifest_.end(), '\n'), 6);
}

TEST_F(VerificationTest, ATruncatedRecordIsRedoneAndTheManifestStaysCorrect) {
  const std::string record = read(paths_.manifest);
  const std::size_t second_line = record.find('\n') + 1;
  write(paths_.manifest, record.substr(0, second_line + 20));  // cut inside line 2
  expect_first_sequence_redone(resume(), "sequences/" + first_.id() + ".jsonl: line 2: ");
  EXPECT_EQ(read(paths_.manifest), record);
  // A record cut at a line boundary (its file list gone) is damaged too.
  write(paths_.manifest, record.substr(0, second_line));
  expect_first_sequence_redone(resume(), "no file list");
}

TEST_F(VerificationTest, AnOlderDatasetWithoutFileListsResumesAndItsRecordsAreStillChecked) {
  // As written before file lists: no "format" in generator.json, records end with a frame line.
  const auto strip_file_list = [](const fs::path& record) {
    const std::string text = read(record);
    write(record, text.substr(0, text.rfind('\n', text.size() - 2) + 1));
  };
  const fs::path other_record =
      sequence_paths(options_.out, plan_dataset(options_).sequences[14].key).manifest;
  strip_file_list(paths_.manifest);
  strip_file_list(other_record);
  write(options_.out / "generator.json",
        R"({"preset": "hello-icubworld", "seed": 7, "frames": 3, "resolution": [64, 48],
            "sequences": 28})");
  const GeneratorResult kept = resume();
  EXPECT_EQ(kept.summary.sequences_skipped, 2u);
  EXPECT_TRUE(notices_.empty());
  EXPECT_EQ(read(options_.out / "manifest.jsonl"), manifest_);

  // What such a record allows is still checked: its frame count, the files its lines name.
  const std::string text = read(paths_.manifest);
  write(paths_.manifest, text.substr(0, text.rfind('\n', text.size() - 2) + 1));
  expect_first_sequence_redone(resume(), "2 frame lines, expected 3");
  strip_file_list(paths_.manifest);
  const fs::path frame = paths_.frames_dir / paths_.frame_name(2);
  fs::remove(frame);
  expect_first_sequence_redone(
      resume(), frame.lexically_relative(options_.out).generic_string() + ": No such file");
}

TEST_F(VerificationTest, ADeletedFrameIsRedone) {
  const fs::path frame = paths_.frames_dir / paths_.frame_name(1);
  const std::string bytes = read(frame);
  fs::remove(frame);
  const std::string name = frame.lexically_relative(options_.out).generic_string();
  expect_first_sequence_redone(resume(), name + ": No such file or directory");
  EXPECT_EQ(read(frame), bytes);
}

TEST_F(VerificationTest, AnEmptiedCropIsRedone) {
  const fs::path crop = paths_.crops_dir / paths_.crop_name(2);
  const std::string bytes = read(crop);
  write(crop, "");
  const std::string name = crop.lexically_relative(options_.out).generic_string();
  expect_first_sequence_redone(resume(),
                               name + ": 0 bytes, recorded " + std::to_string(bytes.size()));
  EXPECT_EQ(read(crop), bytes);
}

TEST_F(VerificationTest, VerifyCatchesACorruptedByteOfTheSameSize) {
  const fs::path frame = paths_.frames_dir / paths_.frame_name(0);
  const std::string bytes = read(frame);
  std::string corrupted = bytes;
  corrupted[corrupted.size() / 2] ^= 0x40;
  write(frame, corrupted);
  // The default check is the size: the corruption goes unseen.
  const GeneratorResult sizes_only = resume();
  EXPECT_EQ(sizes_only.summary.sequences_skipped, 2u);
  EXPECT_TRUE(notices_.empty());
  options_.verify = true;
  expect_first_sequence_redone(resume(), "00000.png: checksum ");
  EXPECT_EQ(read(frame), bytes);
}

TEST_F(VerificationTest, ABadRecordAtAssemblyNamesItsFileAndLineAndKeepsTheManifest) {
  // A record of another shard: this run does not verify it, the assembly reads it.
  options_.resume = false;
  options_.shard = ShardSpec{1, 14};
  generate_dataset(options_, FakeFactory{}.factory());
  const std::string manifest = read(options_.out / "manifest.jsonl");
  const fs::path record = sequence_paths(options_.out, other_shard_).manifest;
  const std::string text = read(record);
  write(record, text.substr(0, text.find('\n') + 1) + "{\"image\": \"cut");
  options_.resume = true;
  options_.shard = ShardSpec{0, 14};
  try {
    resume();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), record.string());
    EXPECT_EQ(e.line().value_or(0), 2);
    EXPECT_TRUE(contains(e.what(), record.string() + ":2: ")) << e.what();
  }
  EXPECT_EQ(read(options_.out / "manifest.jsonl"), manifest);
}

TEST_F(VerificationTest, ResumeWithAnotherInputIsAUsageErrorNamingIt) {
  const auto error_of = [&](GeneratorOptions o) {
    try {
      generate_dataset(o, FakeFactory{}.factory());
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::bad_usage) << e.what();
      EXPECT_EQ(e.field().value_or(""), "resume") << e.what();
      return std::string(e.what());
    }
    return std::string("no error");
  };
  GeneratorOptions o = options_;
  o.seed = 8;
  EXPECT_TRUE(contains(error_of(o), "was generated with seed=7, not 8")) << error_of(o);
  o = options_;
  o.frames = 4;
  EXPECT_TRUE(contains(error_of(o), "was generated with frames=3, not 4")) << error_of(o);
  o = options_;
  write(dir_ / "b.yaml", "objects: []\n");
  o.scene = dir_ / "b.yaml";
  EXPECT_TRUE(contains(
      error_of(o), "was generated with scene=none, not " + (dir_ / "b.yaml").string() + " (hash " +
                       fnv1a64_hex(fnv1a64(std::string_view("objects: []\n"))) + ")"))
      << error_of(o);

  // A dataset made with a scene: another scene file is refused, the same content elsewhere not.
  GeneratorOptions a = options_;
  a.out = dir_ / "with-scene";
  a.resume = false;
  write(dir_ / "a.yaml", "objects: [mug]\n");
  a.scene = dir_ / "a.yaml";
  generate_dataset(a, FakeFactory{}.factory());
  a.resume = true;
  a.scene = dir_ / "b.yaml";
  EXPECT_TRUE(contains(error_of(a), "scene=" + (dir_ / "a.yaml").string() + " (hash "))
      << error_of(a);
  EXPECT_TRUE(contains(error_of(a), ", not " + (dir_ / "b.yaml").string())) << error_of(a);
  fs::copy_file(dir_ / "a.yaml", dir_ / "copy.yaml");
  a.scene = dir_ / "copy.yaml";
  EXPECT_NO_THROW(generate_dataset(a, FakeFactory{}.factory()));

  // An older generator.json, without the newer keys: they are not compared.
  write(options_.out / "generator.json",
        R"({"preset": "hello-icubworld", "seed": 7, "frames": 3, "resolution": [64, 48],
            "sequences": 28})");
  o = options_;
  o.scene = dir_ / "b.yaml";
  EXPECT_NO_THROW(generate_dataset(o, FakeFactory{}.factory()));
  o.seed = 8;
  EXPECT_TRUE(contains(error_of(o), "seed=7, not 8")) << error_of(o);
}

// Holds the lock file `path` as another process would: its own open file, its pid inside.
int hold_lock(const fs::path& path, const std::string& pid) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string text = pid + "\n";
  EXPECT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  return fd;
}

// The message of the error a run with `options` stops with ("no error" if it runs).
std::string refusal_of(const GeneratorOptions& options) {
  try {
    generate_dataset(options, FakeFactory{}.factory());
  } catch (const Error& e) {
    return e.message();
  }
  return "no error";
}

TEST_F(VerificationTest, ASecondWriterIsRefusedNamingTheHolderAndTheLockIsReleased) {
  const fs::path lock_path = DatasetLock::path_in(options_.out, options_.shard);
  EXPECT_EQ(lock_path.filename(), ".lock-shard-0-of-14");
  const int fd = hold_lock(lock_path, "4242");
  EXPECT_EQ(refusal_of(options_),
            "another icub-twin generate (pid 4242) is writing " + options_.out.string());
  ::close(fd);
  EXPECT_NO_THROW(resume());
  EXPECT_FALSE(fs::exists(lock_path));  // not left among the dataset's files

  // A run that fails releases the lock: the next one runs.
  FakeFactory killing;
  killing.kill_sequence = 0;
  options_.resume = false;
  EXPECT_THROW(generate_dataset(options_, killing.factory()), Error);
  EXPECT_FALSE(fs::exists(lock_path));
  EXPECT_NO_THROW(generate_dataset(options_, FakeFactory{}.factory()));
  EXPECT_EQ(read(options_.out / "manifest.jsonl"), manifest_);
}

// The shards of one plan share a directory (an array job); the same shard twice, or a
// whole-plan run beside a shard, is refused.
TEST_F(VerificationTest, OtherShardsShareTheDirectoryButNotAWholePlanRun) {
  const int shard_fd = hold_lock(DatasetLock::path_in(options_.out, ShardSpec{1, 14}), "5151");
  EXPECT_NO_THROW(resume());  // shard 0 runs beside shard 1
  GeneratorOptions whole = options_;
  whole.shard = ShardSpec{};
  EXPECT_EQ(refusal_of(whole),
            "another icub-twin generate (pid 5151) is writing " + options_.out.string());
  ::close(shard_fd);
  const int whole_fd = hold_lock(DatasetLock::path_in(options_.out), "6262");
  EXPECT_EQ(refusal_of(options_),
            "another icub-twin generate (pid 6262) is writing " + options_.out.string());
  ::close(whole_fd);
  EXPECT_NO_THROW(resume());
}

}  // namespace
}  // namespace icub::datasets
