// The World steps the robot as the robot needs: gravity compensated, servos holding their targets.
#include <gtest/gtest.h>

#include <algorithm>

#include "sim/model/scene_spec.hpp"
#include "sim/runtime/world.hpp"

namespace {

TEST(WorldRobot, ArmsHoldTheirTargetsUnderGravity) {
  icub::sim::World world(icub::sim::load_scene_spec(icub::sim::default_scene_path()));
  ASSERT_NE(world.robot(), nullptr);
  const std::vector<std::string> joints = {"r_shoulder_pitch", "r_shoulder_roll", "r_elbow",
                                           "l_shoulder_pitch", "l_elbow"};
  const icub::sim::Robot& robot = *world.robot();
  // Targets near the rest posture (inside the limits, clear of the table): the arms must hold
  // them against gravity.
  for (const auto& joint : joints) {
    const double margin = 0.1;
    world.set_joint_target(
        joint, std::clamp(world.joint_position(joint) + 0.05, robot.lower_limit(joint) + margin,
                          robot.upper_limit(joint) - margin));
  }
  world.step_for(3.0);
  for (const auto& joint : joints) {
    EXPECT_NEAR(world.joint_position(joint), world.joint_target(joint), 0.01) << joint;
  }
}

TEST(WorldRobot, SceneWithoutRobotHasNoRobotView) {
  auto spec = icub::sim::load_scene_spec(icub::sim::default_scene_path());
  spec.robot.enabled = false;
  icub::sim::World world(spec);
  EXPECT_EQ(world.robot(), nullptr);
  world.step_for(0.1);  // objects still fall and rest
  EXPECT_GT(world.time(), 0.09);
}

}  // namespace
