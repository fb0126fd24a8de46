// The shipped on-the-fly human-mode scenario as shipped (it is the demo: every object shown twice
// for 6 s, 5 questions of 4 s: 68 simulated seconds, 1–3 minutes): its criteria — including the
// voted reaction time in lockstep: median and mean over every request ≤ 1.5 s — and what the
// run must have recorded on the way. One showing per object was not enough: an object seen in
// the question in a pose no training trajectory had was not named
// (docs/tuning.md#two-showings-per-object).
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace icub::scenarios {
namespace {

using testing::metric;

TEST(OnTheFlyHumanScenario, MeetsItsCriteriaAsShipped) {
  const ScenarioSpec spec = testing::shipped_scenario("on-the-fly-human.yaml");
  const ScenarioResult result = run_scenario(spec);

  EXPECT_TRUE(result.success()) << testing::failed_criteria(result);
  EXPECT_LE(metric(result, "reaction_time_median_s"), 1.5);
  EXPECT_LE(metric(result, "reaction_time_mean_s"), 1.5);
  // The p90 is over every request and never above the max.
  EXPECT_LE(metric(result, "reaction_time_p90_s"), metric(result, "reaction_time_max_s"));
  EXPECT_DOUBLE_EQ(metric(result, "answered_fraction"), 1.0);
  // Lockstep: every frame with a crop was processed, none dropped.
  EXPECT_EQ(metric(result, "frames_dropped_fraction"), 0.0);
  const double simulated = 8 * 6.0 + 5 * 4.0;
  EXPECT_NEAR(metric(result, "simulated_s"), simulated, 1e-9);
  EXPECT_NEAR(static_cast<double>(result.frames.size()), simulated * 20, 2.0);
  // The motion detector's boxes overlap the true boxes.
  EXPECT_GT(metric(result, "detection_iou_mean"), 0.3);
  // One fit when the first question came, then the forget: three classes for the last question.
  EXPECT_GT(metric(result, "fit_ms"), 0.0);
  EXPECT_TRUE(result.metrics.contains("accuracy_after_class_3"));
  EXPECT_FALSE(result.stage_latency_ms.empty());
  EXPECT_FALSE(result.stability.empty());

  int answers = 0, commands = 0;
  double last_t = 0;
  for (const auto& event : result.timeline) {
    answers += event.kind == "answer";
    commands += event.kind == "command";
    EXPECT_GE(event.t + 1e-9, last_t) << "timeline not in time order at " << event.text;
    last_t = std::max(last_t, event.t);
  }
  EXPECT_EQ(commands, 14);
  EXPECT_GE(answers, 5);
  EXPECT_FALSE(result.pictures.empty());
  EXPECT_EQ(result.labels.size(), result.confusion.size());
}

}  // namespace
}  // namespace icub::scenarios
