// One typed command read as a script item (the rehearsal's prompt), the table-top edits
// (place, remove, wait) and recorded outcomes, and a recorded scenario written as YAML and read
// back by the scenario reader unchanged.
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "scenarios/rehearsal.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::scenarios {
namespace {

ScenarioSpec mode_spec(ScenarioMode mode) {
  ScenarioSpec spec;
  spec.mode = mode;
  spec.world.objects["mug"] = "mug_2";
  return spec;
}

std::string refusal(const std::string& text, ScenarioMode mode = ScenarioMode::tabletop) {
  try {
    parse_script_command(text, mode_spec(mode), "command");
  } catch (const Error& e) {
    return e.field().value_or("") + ": " + e.message();
  }
  return "no error";
}

TEST(ScriptCommand, PlaceRemoveAndWaitInShortAndLongForms) {
  const ScenarioSpec spec = mode_spec(ScenarioMode::tabletop);
  ScenarioCommand c = parse_script_command("place bottle at 0.35 -0.1", spec, "command");
  EXPECT_EQ(c.kind, CommandKind::place);
  EXPECT_EQ(c.object, "bottle");
  EXPECT_DOUBLE_EQ(c.x, 0.35);
  EXPECT_DOUBLE_EQ(c.y, -0.1);
  c = parse_script_command("place bottle 0.3 0.2", spec, "command");
  EXPECT_DOUBLE_EQ(c.y, 0.2);
  c = parse_script_command("place: {object: can, x: 0.4, y: 0}", spec, "command");
  EXPECT_EQ(c.object, "can");
  EXPECT_DOUBLE_EQ(c.x, 0.4);
  c = parse_script_command("remove can", spec, "command");
  EXPECT_EQ(c.kind, CommandKind::remove);
  EXPECT_EQ(c.object, "can");
  EXPECT_TRUE(c.label.empty());
  c = parse_script_command("wait 0.25", spec, "command");
  EXPECT_EQ(c.kind, CommandKind::wait);
  EXPECT_DOUBLE_EQ(c.seconds, 0.25);
  c = parse_script_command("push: {label: can, outcome: success}", spec, "command");
  ASSERT_TRUE(c.outcome);
  EXPECT_EQ(*c.outcome, "success");
}

TEST(ScriptCommand, MalformedEditsNameTheCommand) {
  EXPECT_EQ(refusal("place bottle at 0.3"),
            "command.place: expected 'place <object> at <x> <y>' (world metres)");
  EXPECT_EQ(refusal("place bottle at 0.3 x"),
            "command.place: expected 'place <object> at <x> <y>' (world metres)");
  EXPECT_EQ(refusal("place: {object: can, x: 0.4}"), "command.place: needs y (m, world frame)");
  EXPECT_EQ(refusal("wait soon"), "command.wait: needs the seconds to wait, in (0, 600]");
  EXPECT_EQ(refusal("wait 0"), "command.wait: needs the seconds to wait, in (0, 600]");
  EXPECT_EQ(refusal("where bottle now"),
            "command: expected '<command> <label>', got 'where bottle now'");
  EXPECT_EQ(refusal("place mug at 0.3 0.1", ScenarioMode::human),
            "command.place: 'place' is not a command of the human mode");
  EXPECT_EQ(refusal("[unclosed"), ": not a command: end of sequence flow not found");
}

TEST(ScenarioYaml, ARecordedTableTopScriptReadsBackUnchanged) {
  ScenarioSpec spec = mode_spec(ScenarioMode::tabletop);
  spec.name = "recorded";
  spec.seed = 7;
  for (const char* line :
       {"name bottle", "where: {label: bottle, outcome: bottle}", "place can at 0.41 -0.125",
        "wait 0.5", "remove can", "push: {label: bottle, outcome: failure}",
        "what: {object: bottle, expect: bottle, outcome: can}"})
    spec.script.push_back(parse_script_command(line, spec, "command"));
  spec.criteria.push_back({"outcomes_matched", "==", 3, "commands", 0});
  const std::string yaml = scenario_yaml(spec, ".");
  const ScenarioSpec back = parse_scenario_spec(yaml, "back.yaml");
  EXPECT_EQ(back.name, "recorded");
  EXPECT_EQ(back.seed, 7u);
  ASSERT_EQ(back.script.size(), spec.script.size()) << yaml;
  for (size_t i = 0; i < spec.script.size(); ++i) {
    const ScenarioCommand &a = spec.script[i], &b = back.script[i];
    EXPECT_EQ(a.kind, b.kind) << i;
    EXPECT_EQ(a.label, b.label) << i;
    EXPECT_EQ(a.object, b.object) << i;
    EXPECT_EQ(a.expect, b.expect) << i;
    EXPECT_EQ(a.x, b.x) << i;
    EXPECT_EQ(a.y, b.y) << i;
    EXPECT_EQ(a.seconds, b.seconds) << i;
    EXPECT_EQ(a.outcome, b.outcome) << i;
  }
  ASSERT_EQ(back.criteria.size(), 1u);
  EXPECT_EQ(back.criteria[0].metric, "outcomes_matched");
  EXPECT_EQ(back.criteria[0].op, "==");
  EXPECT_EQ(back.criteria[0].value, 3);
}

TEST(ScenarioYaml, ARecordedHumanModeScriptKeepsItsObjectsSecondsAndDay) {
  ScenarioSpec spec = mode_spec(ScenarioMode::human);
  spec.name = "human";
  spec.world.day.seed = 42;
  spec.world.day.camera_noise_sigma = 3.5;
  spec.world.frame_rate = 15;
  spec.voting.buffer = 9;
  spec.script.push_back(
      parse_script_command("train: {label: cup, object: mug_2, seconds: 2.5}", spec, "command"));
  spec.script.push_back(parse_script_command(
      "what: {object: mug_2, expect: cup, seconds: 1.5, outcome: cup}", spec, "command"));
  const ScenarioSpec back = parse_scenario_spec(scenario_yaml(spec, "."), "back.yaml");
  EXPECT_EQ(back.world.day.seed, 42u);
  EXPECT_EQ(back.world.day.camera_noise_sigma, 3.5);
  EXPECT_EQ(back.world.frame_rate, 15);
  EXPECT_EQ(back.voting.buffer, 9);
  EXPECT_EQ(back.world.objects.at("mug"), "mug_2");
  ASSERT_EQ(back.script.size(), 2u);
  EXPECT_EQ(back.script[0].object, "mug_2");
  EXPECT_EQ(back.script[0].seconds, 2.5);
  EXPECT_EQ(back.script[1].expect, "cup");
  EXPECT_EQ(back.script[1].seconds, 1.5);
  EXPECT_EQ(back.script[1].outcome, std::optional<std::string>("cup"));
}

}  // namespace
}  // namespace icub::scenarios
