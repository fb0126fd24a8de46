// Helpers of the scenario tests: load a shipped scenario and shrink it to a CI-sized run.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenarios/scenario_report.hpp"
#include "scenarios/scenario_runner.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::testing {

inline scenarios::ScenarioSpec shipped_scenario(const std::string& file) {
  return scenarios::load_scenario_spec(
      (std::filesystem::path(scenarios::shipped_scenarios_directory()) / file).string());
}

// Every `train` shows its object for `train_s`, every `what` for `what_s` (0: unchanged).
inline void shorten(scenarios::ScenarioSpec& spec, double train_s, double what_s) {
  for (auto& command : spec.script) {
    if (command.kind == scenarios::CommandKind::train && train_s > 0) command.seconds = train_s;
    if (command.kind == scenarios::CommandKind::what && what_s > 0) command.seconds = what_s;
  }
}

// Every criterion of the run, as one message per failure (empty when all succeeded).
inline std::string failed_criteria(const scenarios::ScenarioResult& result) {
  std::string failures;
  for (const auto& criterion : result.criteria) {
    if (!criterion.success) failures += scenarios::describe(criterion) + "\n";
  }
  if (result.criteria.empty()) failures = "no criteria\n";
  return failures;
}

inline double metric(const scenarios::ScenarioResult& result, const std::string& name) {
  const auto found = result.metrics.find(name);
  if (found == result.metrics.end()) {
    ADD_FAILURE() << "metric " << name << " was not produced";
    return std::nan("");
  }
  return found->second;
}

}  // namespace icub::testing
