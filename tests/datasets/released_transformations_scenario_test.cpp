// `generate --preset transformations` with the real twin, read back as a user of the released
// iCubWorld Transformations would: the tree passes the release checker (every file, line and
// rule of docs/datasets.md#the-released-icubworld-transformations-format), the depth cue's box
// overlaps the true box on ≥ 85% of the written frames of every set, the frames left out are
// in the manifest with their reason, and the eyes' frame lists differ as real ones do.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "datasets/dataset_generator.hpp"
#include "datasets/dataset_verification.hpp"
#include "datasets/icubworld_release_check.hpp"

namespace icub::datasets {
namespace {
namespace fs = std::filesystem;

std::set<std::string> jpegs(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".jpg") names.insert(entry.path().filename().string());
  return names;
}

class ReleasedTransformations : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("icub_twin_released_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    options_.preset = DatasetPreset::transformations;
    options_.out = root_;
    options_.categories = "mug,sprayer";
    options_.instances = 1;
    options_.frames = 30;
    options_.jobs = 2;
    result_ = generate_dataset(options_, exploration_session_factory());
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static inline fs::path root_;
  static inline GeneratorOptions options_;
  static inline GeneratorResult result_;
};

TEST_F(ReleasedTransformations, TheTreeFollowsTheReleasedFormatRuleByRule) {
  ReleaseCheckOptions check;
  check.check_frame_count = false;  // 30 frames per folder: a short set, by request
  const ReleaseCheckReport report = check_icubworld_release(root_, check);
  std::string listed;
  for (const ReleaseDeviation& d : report.deviations)
    listed += d.path + ":" + std::to_string(d.line) + " [" + d.rule + "] " + d.message + "\n";
  EXPECT_EQ(report.deviation_count, 0u) << listed;
  EXPECT_EQ(report.counts.parts, 2u);  // mug in part3, sprayer in part4
  EXPECT_EQ(report.counts.cropped_parts, 2u);
  EXPECT_GT(report.counts.annotations, 0u);
  // The twin's own bookkeeping is whole too.
  EXPECT_TRUE(verify_dataset(root_, FileCheck::checksum).ok());
}

TEST_F(ReleasedTransformations, EachObjectHasItsOwnDayPairAndMixIsTwiceAsLong) {
  for (const std::string object : {"part3/mug/mug1", "part4/sprayer/sprayer1"}) {
    std::set<int> days;
    for (const auto& entry : fs::directory_iterator(root_ / object / "ROT2D"))
      days.insert(std::stoi(entry.path().filename().string().substr(3)));
    ASSERT_EQ(days.size(), 2u) << object;
    EXPECT_EQ(*days.begin() % 2, 1) << object;
    EXPECT_EQ(*days.rbegin(), *days.begin() + 1) << object;
  }
  std::map<std::string, int> frames;
  for (const ManifestRecord& r : read_manifest(result_.manifest)) ++frames[r.set];
  EXPECT_EQ(frames["ROT2D"], 2 * 2 * 30);  // two objects, two days
  EXPECT_EQ(frames["MIX"], 2 * 2 * 60);
}

TEST_F(ReleasedTransformations, DepthBoxesOverlapTheObjectOnMostWrittenFramesOfEverySet) {
  std::map<std::string, std::pair<int, int>> per_set;  // written, IoU ≥ 0.5
  std::map<std::string, int> reasons;
  for (const ManifestRecord& r : read_manifest(result_.manifest)) {
    if (!r.not_written.empty()) ++reasons[r.not_written];
    if (r.image.empty()) continue;
    ++per_set[r.set].first;
    if (r.iou >= 0.5) ++per_set[r.set].second;
  }
  ASSERT_EQ(per_set.size(), 5u);
  for (const auto& [set, counts] : per_set) {
    std::printf("%s: %d written, IoU >= 0.5 on %.1f%%\n", set.c_str(), counts.first,
                100.0 * counts.second / counts.first);
    EXPECT_GE(double(counts.second) / counts.first, 0.85) << set;
  }
  for (const auto& [reason, n] : reasons) std::printf("not written (%s): %d\n", reason.c_str(), n);
  // Each eye drops about 2% of its frames on its own; no other reason should be common.
  EXPECT_GT(reasons["dropped by the left eye"] + reasons["dropped by the right eye"], 0);
  for (const auto& [reason, n] : reasons) EXPECT_LT(n, 100) << reason;
  EXPECT_EQ(result_.summary.quality.released_left_frames,
            std::uint64_t(per_set["ROT2D"].first + per_set["ROT3D"].first + per_set["SCALE"].first +
                          per_set["TRANSL"].first + per_set["MIX"].first));
}

TEST_F(ReleasedTransformations, FramesCarryARunningCounterAndTheEyesDropOnTheirOwn) {
  bool eyes_differ = false;
  for (const auto& entry : fs::recursive_directory_iterator(root_ / "part3")) {
    if (entry.path().filename() != "left") continue;
    const std::set<std::string> left = jpegs(entry.path());
    const std::set<std::string> right = jpegs(entry.path().parent_path() / "right");
    if (left != right) eyes_differ = true;
    for (const std::string& name : left) EXPECT_EQ(name.size(), 12u) << name;  // 8 digits .jpg
  }
  EXPECT_TRUE(eyes_differ);
  // The counter runs on through an object's sets on a day: ROT3D starts after ROT2D ends.
  const fs::path mug = root_ / "part3/mug/mug1";
  const std::string day = fs::directory_iterator(mug / "ROT2D")->path().filename().string();
  const std::set<std::string> rot2d = jpegs(mug / "ROT2D" / day / "left");
  const std::set<std::string> rot3d = jpegs(mug / "ROT3D" / day / "left");
  ASSERT_FALSE(rot2d.empty());
  ASSERT_FALSE(rot3d.empty());
  EXPECT_LT(*rot2d.rbegin(), *rot3d.begin());
  EXPECT_GE(std::stoi(*rot3d.begin()) - std::stoi(*rot2d.begin()), 30);
}

}  // namespace
}  // namespace icub::datasets
