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

void the_tree_follows_the_released_format_rule_by_rule(const fs::path& root) {
  ReleaseCheckOptions check;
  check.check_frame_count = false;  // 30 frames per folder: a short set, by request
  const ReleaseCheckReport report = check_icubworld_release(root, check);
  std::string listed;
  for (const ReleaseDeviation& d : report.deviations)
    listed += d.path + ":" + std::to_string(d.line) + " [" + d.rule + "] " + d.message + "\n";
  EXPECT_EQ(report.deviation_count, 0u) << listed;
  EXPECT_EQ(report.counts.parts, 2u);  // mug in part3, sprayer in part4
  EXPECT_EQ(report.counts.cropped_parts, 2u);
  EXPECT_GT(report.counts.annotations, 0u);
  // The twin's own bookkeeping is whole too.
  EXPECT_TRUE(verify_dataset(root, FileCheck::checksum).ok());
}

void each_object_has_its_own_day_pair_and_mix_is_twice_as_long(const fs::path& root,
                                                               const GeneratorResult& result) {
  for (const std::string object : {"part3/mug/mug1", "part4/sprayer/sprayer1"}) {
    std::set<int> days;
    for (const auto& entry : fs::directory_iterator(root / object / "ROT2D"))
      days.insert(std::stoi(entry.path().filename().string().substr(3)));
    ASSERT_EQ(days.size(), 2u) << object;
    EXPECT_EQ(*days.begin() % 2, 1) << object;
    EXPECT_EQ(*days.rbegin(), *days.begin() + 1) << object;
  }
  std::map<std::string, int> frames;
  for (const ManifestRecord& r : read_manifest(result.manifest)) ++frames[r.set];
  EXPECT_EQ(frames["ROT2D"], 2 * 2 * 30);  // two objects, two days
  EXPECT_EQ(frames["MIX"], 2 * 2 * 60);
}

void depth_boxes_overlap_the_object_on_most_written_frames_of_every_set(
    const GeneratorResult& result) {
  std::map<std::string, std::pair<int, int>> per_set;  // written, IoU ≥ 0.5
  std::map<std::string, int> reasons;
  for (const ManifestRecord& r : read_manifest(result.manifest)) {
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
  EXPECT_EQ(result.summary.quality.released_left_frames,
            std::uint64_t(per_set["ROT2D"].first + per_set["ROT3D"].first + per_set["SCALE"].first +
                          per_set["TRANSL"].first + per_set["MIX"].first));
}

void frames_carry_a_running_counter_and_the_eyes_drop_on_their_own(const fs::path& root) {
  bool eyes_differ = false;
  for (const auto& entry : fs::recursive_directory_iterator(root / "part3")) {
    if (entry.path().filename() != "left") continue;
    const std::set<std::string> left = jpegs(entry.path());
    const std::set<std::string> right = jpegs(entry.path().parent_path() / "right");
    if (left != right) eyes_differ = true;
    for (const std::string& name : left) EXPECT_EQ(name.size(), 12u) << name;  // 8 digits .jpg
  }
  EXPECT_TRUE(eyes_differ);
  // The counter runs on through an object's sets on a day: ROT3D starts after ROT2D ends.
  const fs::path mug = root / "part3/mug/mug1";
  const std::string day = fs::directory_iterator(mug / "ROT2D")->path().filename().string();
  const std::set<std::string> rot2d = jpegs(mug / "ROT2D" / day / "left");
  const std::set<std::string> rot3d = jpegs(mug / "ROT3D" / day / "left");
  ASSERT_FALSE(rot2d.empty());
  ASSERT_FALSE(rot3d.empty());
  EXPECT_LT(*rot2d.rbegin(), *rot3d.begin());
  EXPECT_GE(std::stoi(*rot3d.begin()) - std::stoi(*rot2d.begin()), 30);
}

// One generated set for every check (gtest_discover_tests runs each test in its own process, so
// separate tests would generate it once each).
TEST(ReleasedTransformations, AGeneratedTreeReadsAsTheReleasedSet) {
  const fs::path root =
      fs::temp_directory_path() / ("icub_twin_released_" + std::to_string(::getpid()));
  fs::remove_all(root);
  GeneratorOptions options;
  options.preset = DatasetPreset::transformations;
  options.out = root;
  options.categories = "mug,sprayer";
  options.instances = 1;
  options.frames = 30;
  options.jobs = 2;
  options.worker_command = {ICUB_TWIN_CLI, "--quiet", "generator-worker"};  // one GL per process
  const GeneratorResult result = generate_dataset(options, exploration_session_factory());
  {
    SCOPED_TRACE("the released format, rule by rule");
    the_tree_follows_the_released_format_rule_by_rule(root);
  }
  {
    SCOPED_TRACE("day pairs and MIX");
    each_object_has_its_own_day_pair_and_mix_is_twice_as_long(root, result);
  }
  {
    SCOPED_TRACE("depth boxes");
    depth_boxes_overlap_the_object_on_most_written_frames_of_every_set(result);
  }
  {
    SCOPED_TRACE("frame counter and drops");
    frames_carry_a_running_counter_and_the_eyes_drop_on_their_own(root);
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace icub::datasets
