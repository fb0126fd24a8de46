// The shipped table-top scenario: four objects named from one viewpoint each, what/where, then
// every action (point, touch, push, grasp) on every object — 16 requests — judged physically with
// the physical grasp (no weld); actions must succeed on >= 80 % of the requests.
// Measured (seed 1): docs/scenarios.md; every action on every object over seeds 1-3 is the
// tabletop_tabletop_action_sweep_test measurement (disabled, run by hand).
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <set>

#include "scenario_test_support.hpp"

namespace icub::scenarios {
namespace {

using testing::metric;

TEST(TabletopScenario, AsksForEveryActionOnEveryNamedObjectWithThePhysicalGrasp) {
  const ScenarioSpec spec = testing::shipped_scenario("table-top.yaml");
  EXPECT_FALSE(spec.world.grasp_weld);
  std::set<std::string> named;
  std::map<CommandKind, std::set<std::string>> acted;
  for (const ScenarioCommand& command : spec.script) {
    if (command.kind == CommandKind::name) named.insert(command.label);
    if (command.kind == CommandKind::point || command.kind == CommandKind::touch ||
        command.kind == CommandKind::push || command.kind == CommandKind::grasp)
      acted[command.kind].insert(command.label);
  }
  EXPECT_GE(named.size(), 3u);
  EXPECT_LE(named.size(), 6u);
  for (CommandKind kind :
       {CommandKind::point, CommandKind::touch, CommandKind::push, CommandKind::grasp})
    EXPECT_EQ(acted[kind], named) << to_string(kind);
}

TEST(TabletopScenario, ActionsSucceedOnAtLeastEightyPercent) {
  const ScenarioSpec spec = testing::shipped_scenario("table-top.yaml");
  const ScenarioResult result = run_scenario(spec);
  EXPECT_TRUE(result.success()) << testing::failed_criteria(result);
  EXPECT_GE(metric(result, "action_success_rate"), 0.8);
  EXPECT_EQ(metric(result, "action_requests"), 16.0);
  EXPECT_EQ(metric(result, "candidate_recall"), 1.0);
  // No kind of action is carried by the others.
  for (const char* action : {"point", "touch", "push", "grasp"})
    EXPECT_GE(metric(result, std::string("action_success_rate.") + action), 0.5) << action;
  int actions = 0;
  for (const auto& event : result.timeline) {
    if (event.kind != "action") continue;
    ++actions;
    std::cout << event.text << "\n";
    EXPECT_EQ(event.text.find("weld"), std::string::npos) << event.text;
  }
  EXPECT_EQ(actions, 16);
}

}  // namespace
}  // namespace icub::scenarios
