// What the mode runners (exploration_runner.cpp, tabletop_runner.cpp, stability_runner.cpp) share
// while acting a scenario out; private to libscenarios.
#pragma once

#include <chrono>
#include <string>

#include "common/error.hpp"
#include "scenarios/scenario_runner.hpp"

namespace icub::scenarios {

struct RunContext {
  const ScenarioSpec& spec;
  const RunOptions& options;
  ScenarioResult& result;
  bool realtime = false;
  double clock = 0;  // simulated seconds since the scenario started

  void event(double t, const std::string& kind, const std::string& text) {
    result.timeline.push_back({t, kind, text});
  }
  void log(const std::string& text) const {
    if (options.progress) options.progress(text);
  }
  bool want_picture() const {
    return static_cast<int>(result.pictures.size()) < options.max_pictures;
  }
  // An error about one command of the script: names the scenario file and the command's line.
  [[noreturn]] void fail(const ScenarioCommand& command, const std::string& message) const {
    throw Error(message).file(spec.source_file).line(command.line).field(to_string(command.kind));
  }
};

// Recorded outcomes (ScenarioCommand::outcome) against what this run did: a difference is a
// `replay` event naming the command (`what`: "push mug", "what mug_2").
struct OutcomeTally {
  int recorded = 0, matched = 0;

  void check(RunContext& c, double t, const ScenarioCommand& command, const std::string& what,
             const std::string& outcome) {
    if (!command.outcome) return;
    ++recorded;
    if (*command.outcome == outcome) {
      ++matched;
      return;
    }
    c.event(t, "replay",
            what + ": '" + outcome + "' where the recording had '" + *command.outcome + "'");
  }
  void add_metrics(ScenarioResult& result) const {
    if (recorded == 0) return;
    result.metrics["outcomes_recorded"] = recorded;
    result.metrics["outcomes_matched"] = matched;
  }
};

inline double wall_ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Seed of the i-th session of a scenario: distinct per command, reproducible from the seed.
inline std::uint64_t session_seed(std::uint64_t scenario_seed, std::size_t index) {
  return scenario_seed * 1'000'003ULL + 7919ULL * (index + 1);
}

void run_exploration(RunContext& context);  // human and robot modes
void run_tabletop(RunContext& context);
void run_stability(RunContext& context);
// Learner updates → training metrics and timeline "learn" events are added by the callers;
// this adds training_ms_per_update, fit_ms and the incremental update_ms_class_<n>.
struct LearnerUpdate;
void add_training_metrics(const std::vector<LearnerUpdate>& updates, ScenarioResult& result);

}  // namespace icub::scenarios
