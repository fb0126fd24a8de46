// Baselines for CI: a run stored with tolerances, regressions detected and named, runs within
// tolerance passing, and baseline-file errors naming the field (scenarios/scenario_report.hpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "scenarios/report/report_test_support.hpp"
#include "scenarios/scenario_report.hpp"
#include "support/run_command.hpp"

namespace icub::scenarios {
namespace {

using icub::testing::make_result;
using icub::testing::read_text_file;
using icub::testing::TemporaryDirectory;
using ::testing::HasSubstr;

TEST(ReportBaseline, WrittenFromARunAndReadBackTheSameRunPasses) {
  const ScenarioResult r = make_result();
  TemporaryDirectory temporary;
  const auto file = temporary.path() / "baseline.json";
  write_baseline(r, file);
  const Baseline baseline = read_baseline(file);
  EXPECT_EQ(baseline.scenario, "on-the-fly-human");
  EXPECT_EQ(baseline.seed, 42u);
  EXPECT_EQ(baseline.realtime, false);
  // Compute timings are left out by default; everything else is kept with its value.
  EXPECT_FALSE(baseline.metrics.contains("latency_features_ms"));
  ScenarioResult timings = r;
  timings.metrics = {
      {"update_ms_class_2", 3211}, {"latency_ms.total", 0.7}, {"fit_ms", 3},    {"wall_s", 12.4},
      {"training_time_s", 3.2},    {"reaction_time_s", 1.2},  {"msd_mean", 0.7}};
  const Baseline only_simulated = make_baseline(timings);
  EXPECT_EQ(only_simulated.metrics.size(), 2u);  // reaction_time_s and msd_mean
  EXPECT_TRUE(only_simulated.metrics.contains("reaction_time_s"));
  ASSERT_TRUE(baseline.metrics.contains("detection_iou"));
  EXPECT_DOUBLE_EQ(baseline.metrics.at("detection_iou").value, 0.6180339887498949);
  // tolerance = max(0.02, 5% of the value)
  EXPECT_DOUBLE_EQ(baseline.metrics.at("voted_accuracy").tolerance, 0.04375);
  EXPECT_DOUBLE_EQ(baseline.metrics.at("frames").tolerance, 0.05 * 40);
  EXPECT_DOUBLE_EQ(baseline.metrics.at("frame_accuracy").tolerance, 0.0355);
  EXPECT_DOUBLE_EQ(baseline.metrics.at("label_flicker_per_s").tolerance, 0.02);  // the floor
  EXPECT_TRUE(find_regressions(r, baseline).empty());
}

TEST(ReportBaseline, DirectionsComeFromTheCriteriaThenTheName) {
  const ScenarioResult r = make_result();
  EXPECT_EQ(regression_direction(r, "voted_accuracy"), RegressionDirection::lower);    // >=
  EXPECT_EQ(regression_direction(r, "reaction_time_s"), RegressionDirection::higher);  // <=
  EXPECT_EQ(regression_direction(r, "frame_accuracy"), RegressionDirection::lower);    // name
  EXPECT_EQ(regression_direction(r, "label_flicker_per_s"), RegressionDirection::higher);
  EXPECT_EQ(regression_direction(r, "frames"), RegressionDirection::both);
}

TEST(ReportBaseline, RegressionBeyondToleranceIsDetectedAndNamed) {
  ScenarioResult run = make_result();
  const Baseline baseline = make_baseline(run);
  run.metrics["voted_accuracy"] = 0.875 - 0.05;    // tolerance 0.04375: a regression
  run.metrics["reaction_time_s"] = 1.25 + 0.05;    // tolerance 0.0625: within
  run.metrics["label_flicker_per_s"] = 0.4 - 0.3;  // better (lower): never a regression
  run.metrics["frames"] = 30;                      // "both", tolerance 2
  run.metrics.erase("detection_iou");              // missing
  const std::vector<Regression> regressions = find_regressions(run, baseline);
  std::vector<std::string> names;
  for (const Regression& r : regressions) names.push_back(r.metric);
  EXPECT_EQ(names, (std::vector<std::string>{"detection_iou", "frames", "voted_accuracy"}));
  EXPECT_THAT(regressions[0].message, HasSubstr("detection_iou regressed: not produced"));
  EXPECT_FALSE(regressions[0].actual);
  EXPECT_THAT(regressions[1].message, HasSubstr("frames regressed: 30 < 40 − 2"));
  EXPECT_THAT(regressions[2].message, HasSubstr("voted_accuracy regressed: 0.825 < 0.875"));
  EXPECT_THAT(regressions[2].message, HasSubstr("lower is a regression"));
}

TEST(ReportBaseline, WithinToleranceOnEitherSidePasses) {
  ScenarioResult run = make_result();
  const Baseline baseline = make_baseline(run);
  run.metrics["voted_accuracy"] = 0.875 - 0.04;
  run.metrics["frame_accuracy"] = 0.99;  // higher is better: a big rise is fine
  run.metrics["frames"] = 41;
  run.metrics["latency_features_ms"] = 50;  // not in the baseline: ignored
  run.metrics["new_metric"] = 3;            // not in the baseline: ignored
  EXPECT_TRUE(find_regressions(run, baseline).empty());
}

TEST(ReportBaseline, ComputeTimingsOnlyWhenAskedWithTheirOwnTolerance) {
  ScenarioResult run = make_result();
  BaselineOptions options;
  options.include_compute_timings = true;
  options.timing_relative_tolerance = 0.5;
  const Baseline baseline = make_baseline(run, options);
  ASSERT_TRUE(baseline.metrics.contains("latency_features_ms"));
  EXPECT_EQ(baseline.metrics.at("latency_features_ms").regression, RegressionDirection::higher);
  run.metrics["latency_features_ms"] = 3.0;  // 2.1 + 50% = 3.15
  EXPECT_TRUE(find_regressions(run, baseline).empty());
  run.metrics["latency_features_ms"] = 3.3;
  ASSERT_EQ(find_regressions(run, baseline).size(), 1u);
  options.relative_tolerance = -1;
  EXPECT_THROW(make_baseline(run, options), Error);
}

TEST(ReportBaseline, AnotherScenariosBaselineIsAUsageError) {
  ScenarioResult run = make_result();
  const Baseline baseline = make_baseline(run);
  run.name = "table-top";
  try {
    find_regressions(run, baseline);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
    EXPECT_THAT(e.what(), HasSubstr("on-the-fly-human"));
  }
}

TEST(ReportBaseline, BadFilesNameTheFileAndField) {
  TemporaryDirectory temporary;
  const auto file = temporary.path() / "bad.json";
  const auto expect_error = [&](const std::string& text, const std::string& field) {
    { std::ofstream(file) << text; }
    try {
      read_baseline(file);
      FAIL() << text;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.json")) << text;
      EXPECT_THAT(e.what(), HasSubstr(field)) << text;
    }
  };
  expect_error("{", "not valid JSON");
  expect_error(R"({"metrics": {}})", "format");
  expect_error(R"({"format": "icub-twin-baseline/1"})", "metrics");
  expect_error(R"({"format": "icub-twin-baseline/1", "metrics": {"a": {"tolerance": 1}}})",
               "metrics.a.value");
  expect_error(
      R"({"format": "icub-twin-baseline/1", "metrics": {"a": {"value": 1, "tolerance": -1}}})",
      "metrics.a.tolerance");
  expect_error(
      R"({"format": "icub-twin-baseline/1", "metrics": {"a": {"value": 1, "regression": "up"}}})",
      "metrics.a.regression");
  expect_error(R"({"format": "icub-twin-baseline/1", "metrics": {"a": {"value": 1, "tol": 1}}})",
               "metrics.a.tol");
  EXPECT_THROW(read_baseline(temporary.path() / "absent.json"), Error);
}

TEST(ReportBaseline, HandWrittenFileWithDefaults) {
  TemporaryDirectory temporary;
  const auto file = temporary.path() / "hand.json";
  {
    std::ofstream(file) << R"({"format": "icub-twin-baseline/1",
      "metrics": {"voted_accuracy": {"value": 0.9, "tolerance": 0.01, "regression": "lower"},
                  "frames": {"value": 40}}})";
  }
  const Baseline baseline = read_baseline(file);
  EXPECT_TRUE(baseline.scenario.empty());  // matches any scenario
  EXPECT_EQ(baseline.metrics.at("frames").regression, RegressionDirection::both);
  EXPECT_EQ(baseline.metrics.at("frames").tolerance, 0.0);
  const auto regressions = find_regressions(make_result(), baseline);
  ASSERT_EQ(regressions.size(), 1u);
  EXPECT_EQ(regressions[0].metric, "voted_accuracy");
}

}  // namespace
}  // namespace icub::scenarios
