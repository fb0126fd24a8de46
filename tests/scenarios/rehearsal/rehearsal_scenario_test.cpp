// A rehearsal driven command by command, as the prompt and the live view drive it: answers and
// action results print as they happen, mistakes are one line and the session goes on, the clock
// runs between commands unless paused, the table can be edited, and the saved session replays
// with the scenario runner to the same answers and outcomes — in table-top and in human mode.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "common/error.hpp"
#include "scenarios/rehearsal.hpp"
#include "scenarios/scenario_runner.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::scenarios {
namespace {

std::string joined(const RehearsalReply& reply) {
  std::string text;
  for (const auto& line : reply.lines) text += line + "\n";
  return text;
}

bool says(const RehearsalReply& reply, const std::string& words) {
  return joined(reply).find(words) != std::string::npos;
}

// The answers and action results of a timeline, in order, without their times.
std::vector<std::string> said(const ScenarioResult& result) {
  std::vector<std::string> lines;
  for (const auto& e : result.timeline)
    if (e.kind == "answer" || e.kind == "action") lines.push_back(e.kind + ": " + e.text);
  return lines;
}

std::vector<std::string> said(const std::vector<RehearsalReply>& replies) {
  std::vector<std::string> lines;
  for (const auto& reply : replies)
    for (const auto& line : reply.lines) {
      const auto at = line.find("] ");
      const std::string text = at == std::string::npos ? line : line.substr(at + 2);
      if (text.rfind("answer: ", 0) == 0 || text.rfind("action: ", 0) == 0) lines.push_back(text);
    }
  return lines;
}

// Types lines into a rehearsal as the prompt does, keeping the replies of the accepted ones.
struct Teacher {
  Rehearsal& rehearsal;
  std::vector<RehearsalReply> replies;

  RehearsalReply run(const std::string& line) {
    const RehearsalReply reply = rehearsal.execute(line);
    EXPECT_TRUE(reply.ok) << line << " → " << joined(reply);
    replies.push_back(reply);
    return reply;
  }
  // A refused line: its one line of help.
  std::string refused(const std::string& line) {
    const RehearsalReply reply = rehearsal.execute(line);
    EXPECT_FALSE(reply.ok) << line;
    EXPECT_EQ(reply.lines.size(), 1u) << joined(reply);
    return reply.lines.empty() ? std::string() : reply.lines.front();
  }
};

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("icub-rehearsal-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

TEST(Rehearsal, TableTopSessionReplaysToTheSameAnswersAndActionResults) {
  ScenarioSpec spec = load_scenario_spec(shipped_scenarios_directory() + "/table-top.yaml");
  spec.world.table_objects = 2;  // bottle and can
  Rehearsal rehearsal(spec);
  Teacher teacher{rehearsal, {}};
  auto run = [&](const std::string& line) { return teacher.run(line); };
  auto refused = [&](const std::string& line) { return teacher.refused(line); };

  EXPECT_TRUE(says(run("name bottle"), "learn: bottle: one view"));
  EXPECT_TRUE(says(run("name can"), "learn: can: one view"));
  EXPECT_EQ(refused("nmae can"),
            "unknown command 'nmae' — did you mean 'name'? (help lists the commands)");
  EXPECT_EQ(refused("where botle"), "'botle' was never named — did you mean 'bottle'?");
  EXPECT_EQ(refused("name cna"),
            "no scene object 'cna' — did you mean 'can'? (on the table: bottle, can)");
  EXPECT_NE(refused("place can at 3 3").find("(3, 3) is off the table: x in ["), std::string::npos);
  EXPECT_NE(refused("step many").find("step needs a number"), std::string::npos);

  // The clock: still while paused, N steps by hand, running again after resume.
  const double t0 = rehearsal.time();
  EXPECT_TRUE(says(run("pause"), "paused"));
  rehearsal.idle(1.0);
  EXPECT_DOUBLE_EQ(rehearsal.time(), t0);
  run("step 50");
  EXPECT_NEAR(rehearsal.time(), t0 + 0.1, 1e-9);
  run("resume");
  rehearsal.idle(0.1);
  EXPECT_NEAR(rehearsal.time(), t0 + 0.2, 1e-9);

  EXPECT_TRUE(says(run("place can at 0.36 0.18"), "table: placed can at (0.360, 0.180) m"));
  EXPECT_TRUE(says(run("where can"), "answer: where can → candidate"));
  EXPECT_TRUE(says(run("point bottle"), "action: point bottle: "));
  const std::vector<std::string> rehearsed = said(teacher.replies);
  ASSERT_EQ(rehearsed.size(), 2u);

  const std::string file = temp_path("table-top.yaml");
  EXPECT_TRUE(says(run("save " + file), "saved "));
  const ScenarioSpec saved = load_scenario_spec(file);
  // The paused steps and the idle time are waits; the refused lines are not recorded.
  int waits = 0;
  for (const auto& command : saved.script) waits += command.kind == CommandKind::wait;
  EXPECT_EQ(waits, 1);
  EXPECT_EQ(saved.script.size(), 6u);
  const ScenarioResult replayed = run_scenario(saved);
  EXPECT_EQ(said(replayed), rehearsed);
  EXPECT_EQ(replayed.metrics.at("outcomes_matched"), 2);
  for (const auto& criterion : replayed.criteria)
    EXPECT_TRUE(criterion.success) << criterion.metric;

  // A recorded outcome the replay does not reproduce fails the run, naming the command.
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("outcome: \"", text.find("where:"));
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 10, "not-");
  const ScenarioResult changed = run_scenario(
      parse_scenario_spec(text, file, std::filesystem::path(file).parent_path().string()));
  EXPECT_EQ(changed.metrics.at("outcomes_matched"), 1);
  bool replay_event = false;
  for (const auto& e : changed.timeline) replay_event |= e.kind == "replay";
  EXPECT_TRUE(replay_event);
  std::filesystem::remove(file);

  EXPECT_TRUE(says(run("reset"), "reset"));
  EXPECT_EQ(refused("where can"), "'can' was never named (name an object first: name <object>)");
}

TEST(Rehearsal, HumanModeShowTrainWhatReplays) {
  ScenarioSpec spec = load_scenario_spec(shipped_scenarios_directory() + "/on-the-fly-human.yaml");
  spec.train_seconds = 3;
  spec.what_seconds = 2;
  Rehearsal rehearsal(spec);
  Teacher teacher{rehearsal, {}};
  auto run = [&](const std::string& line) { return teacher.run(line); };
  EXPECT_FALSE(rehearsal.execute("train cup").ok);  // nothing shown yet, no world.objects entry
  EXPECT_NE(joined(rehearsal.execute("show mgu_2")).find("no catalogue object 'mgu_2'"),
            std::string::npos);
  EXPECT_NE(joined(rehearsal.execute("step 5")).find("is a table-top command"), std::string::npos);
  run("show mug_2");                                  // nothing learned yet: no answer
  EXPECT_TRUE(says(run("train cup"), "learn: cup"));  // the object shown last
  run("show car_1");
  EXPECT_TRUE(says(run("train car"), "learn: car"));
  run("what cup");  // the object taught as cup
  const std::vector<std::string> rehearsed = said(teacher.replies);
  ASSERT_EQ(rehearsed.size(), 3u);

  const std::string file = temp_path("human.yaml");
  rehearsal.save(file);
  const ScenarioSpec saved = load_scenario_spec(file);
  ASSERT_EQ(saved.script.size(), 5u);
  EXPECT_EQ(saved.script[1].object, "mug_2");
  EXPECT_EQ(saved.script[3].object, "car_1");
  EXPECT_EQ(saved.script[4].object, "mug_2");
  EXPECT_EQ(saved.script[4].expect, "cup");
  const ScenarioResult replayed = run_scenario(saved);
  EXPECT_EQ(said(replayed), rehearsed);
  EXPECT_EQ(replayed.metrics.at("outcomes_matched"), 3);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace icub::scenarios
