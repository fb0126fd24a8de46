// End to end on grocery-10 (real photographs, 10 classes, 40 train / 40 test images each): MLCW
// against max pooling with the same LLC coder and the same dictionary (K = 256 to keep CI fast).
// Both must be well above chance (0.1), and MLCW must name at least as many test images right as
// max pooling: the paper's pooling order, on real photographs (docs/tuning.md#test-thresholds).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "recognition/comparison.hpp"

namespace {

using namespace icub::recognition;

TEST(MlcwScenario, MlcwAndMaxPoolingOnGrocery10) {
  const std::filesystem::path root =
      std::filesystem::path(ICUB_TWIN_SHARED_DIR) / "datasets" / "grocery-10";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no dataset at " << root;
  ComparisonOptions options;
  options.dictionary.size = 256;
  options.dictionary.max_samples = 200'000;
  options.methods = {{"pooling", CoderType::llc, PoolingType::max, {0, 1, 2}},
                     {"pooling", CoderType::llc, PoolingType::mlcw, {0, 1, 2}},
                     {"no pyramid", CoderType::llc, PoolingType::mlcw_fsr, {}}};
  const ComparisonReport report =
      run_comparison(scan_image_folder((root / "train").string()),
                     scan_image_folder((root / "test").string()), options);
  ASSERT_EQ(report.rows.size(), 3u);
  const double max_accuracy = report.rows[0].accuracy;
  const double mlcw_accuracy = report.rows[1].accuracy;
  const double fsr_accuracy = report.rows[2].accuracy;
  RecordProperty("llc_max_accuracy", std::to_string(max_accuracy));
  RecordProperty("llc_mlcw_accuracy", std::to_string(mlcw_accuracy));
  RecordProperty("llc_mlcw_fsr_accuracy", std::to_string(fsr_accuracy));
  std::cout << to_markdown(report, false);
  EXPECT_GE(max_accuracy, 0.4);
  EXPECT_GE(mlcw_accuracy, 0.4);
  EXPECT_GE(fsr_accuracy, 0.3);
  EXPECT_GE(mlcw_accuracy, max_accuracy);
  EXPECT_EQ(report.rows[1].representation_dim, 256 * (21 + 10));
  EXPECT_EQ(report.rows[2].representation_dim, 256 * 10);
}

}  // namespace
