// The demo's path through the whole twin: rendered views of the table objects, learned and named.
#include "scenarios/tabletop_teaching.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "support/run_command.hpp"

namespace {

using icub::scenarios::run_tabletop_teaching;
using icub::scenarios::TabletopTeachingOptions;

TabletopTeachingOptions small_run() {
  TabletopTeachingOptions options;
  options.train_views = 6;
  options.test_views = 4;
  options.dictionary_size = 64;
  return options;
}

TEST(TabletopTeaching, NamesUnseenViewsOfTheTableObjects) {
  const auto result = run_tabletop_teaching(small_run());
  ASSERT_EQ(result.objects.size(), 5u);  // models/scenes/tabletop.yaml
  EXPECT_EQ(result.train_crops, 30);
  EXPECT_EQ(result.test_crops.size(), 20u);
  // Five objects of different shapes and colours: far above chance (0.2) from 6 views each.
  EXPECT_GE(result.accuracy, 0.8);
  for (const auto& crop : result.test_crops) {
    EXPECT_EQ(crop.image.rows, 80);  // human-mode crop side at 320×240 (FACTS §2)
    EXPECT_EQ(crop.image.cols, 80);
  }
}

TEST(TabletopTeaching, SameSeedSameAnswers) {
  const auto first = run_tabletop_teaching(small_run());
  const auto second = run_tabletop_teaching(small_run());
  ASSERT_EQ(first.test_crops.size(), second.test_crops.size());
  for (size_t i = 0; i < first.test_crops.size(); ++i) {
    EXPECT_EQ(cv::norm(first.test_crops[i].image, second.test_crops[i].image, cv::NORM_INF), 0.0);
    EXPECT_EQ(first.test_crops[i].predicted, second.test_crops[i].predicted);
  }
}

TEST(TabletopTeaching, BadOptionsNameTheField) {
  TabletopTeachingOptions options = small_run();
  options.train_views = 1;
  try {
    run_tabletop_teaching(options);
    FAIL() << "expected an error";
  } catch (const icub::Error& error) {
    EXPECT_EQ(error.field().value_or(""), "train_views");
  }
}

TEST(TabletopTeaching, DemoCommandWritesItsReport) {
  const std::string dir = ::testing::TempDir() + "demo-report";
  const auto result = icub::testing::run_command(
      std::string(ICUB_TWIN_CLI) + " -q demo --train-views 4 --test-views 2 --report " + dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("accuracy"), std::string::npos);
  const auto report = nlohmann::json::parse(icub::testing::read_text_file(dir + "/report.json"));
  EXPECT_EQ(report["test_crops"].get<int>(), 10);
  EXPECT_GE(report["accuracy"].get<double>(), 0.0);
  EXPECT_LE(report["accuracy"].get<double>(), 1.0);
  EXPECT_EQ(report["per_object_accuracy"].size(), 5u);
}

}  // namespace
