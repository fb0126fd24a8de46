// The shipped table-top scenario: five objects named from one viewpoint each, then what/where
// and point/touch/push/grasp judged physically; actions must succeed on ≥ 80% of the requests.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace icub::scenarios {
namespace {

using testing::metric;

TEST(TabletopScenario, ActionsSucceedOnAtLeastEightyPercent) {
  const ScenarioSpec spec = testing::shipped_scenario("table-top.yaml");
  const ScenarioResult result = run_scenario(spec);
  EXPECT_TRUE(result.success()) << testing::failed_criteria(result);
  EXPECT_GE(metric(result, "action_success_rate"), 0.8);
  EXPECT_EQ(metric(result, "action_requests"), 4.0);
  EXPECT_GE(metric(result, "candidate_recall"), 0.8);
  int actions = 0;
  for (const auto& event : result.timeline) actions += event.kind == "action";
  EXPECT_EQ(actions, 4);
}

}  // namespace
}  // namespace icub::scenarios
