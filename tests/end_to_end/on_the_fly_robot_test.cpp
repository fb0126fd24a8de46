// The shipped robot-mode scenario at a CI size: the iCub explores each object in its own hand
// (two hand-overs each), the crop is the square around the hand from the kinematics; its
// criteria (voted reaction time ≤ 1.5 s in lockstep).
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace icub::scenarios {
namespace {

using testing::metric;

TEST(OnTheFlyRobotScenario, MeetsItsCriteriaAtCiSize) {
  ScenarioSpec spec = testing::shipped_scenario("on-the-fly-robot.yaml");
  testing::shorten(spec, 2.5, 2.0);
  const ScenarioResult result = run_scenario(spec);
  EXPECT_TRUE(result.success()) << testing::failed_criteria(result);
  EXPECT_LE(metric(result, "reaction_time_max_s"), 1.5);
  EXPECT_EQ(result.mode, "robot");
  // The crop square around the hand overlaps the held object's true box.
  EXPECT_GT(metric(result, "detection_iou_mean"), 0.3);
}

}  // namespace
}  // namespace icub::scenarios
