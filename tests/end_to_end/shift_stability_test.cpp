// The shipped shift-stability scenario: the paper's Fig. 5 ordering on twin frames — BCE codes
// are more shift-stable than SC and LLC (support overlap under a 2-px grid shift; between
// consecutive frames, support overlap against SC and unit-norm code change against LLC).
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace icub::scenarios {
namespace {

using testing::metric;

TEST(ShiftStabilityScenario, BceIsMoreStableThanScAndLlc) {
  const ScenarioSpec spec = testing::shipped_scenario("shift-stability.yaml");
  const ScenarioResult result = run_scenario(spec);
  EXPECT_TRUE(result.success()) << testing::failed_criteria(result);
  EXPECT_GT(metric(result, "shift.bce.support_overlap"),
            metric(result, "shift.sc.support_overlap"));
  EXPECT_GT(metric(result, "shift.bce.support_overlap"),
            metric(result, "shift.llc.support_overlap"));
  EXPECT_GT(metric(result, "consecutive.bce.support_overlap"),
            metric(result, "consecutive.sc.support_overlap"));
  EXPECT_LT(metric(result, "consecutive.bce.normalized_msd"),
            metric(result, "consecutive.llc.normalized_msd"));
  EXPECT_GE(metric(result, "crops"), 20.0);
  EXPECT_FALSE(result.stability.empty());
}

}  // namespace
}  // namespace icub::scenarios
