// The flags that put another recognizer under test (docs/recognizer-protocol.md), shared by
// run, demo, evaluate and compare:
//   --recognizer-command CMD   a process speaking the protocol (CMD run by /bin/sh)
//   --recognizer-plugin LIB    a shared library (scenarios/recognizer_plugin.hpp)
//   --recognizer-timeout-ms N  the longest wait for one reply of the process
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "scenarios/scenario_spec.hpp"

namespace icub::cli {

struct RecognizerFlags {
  std::string command;
  std::string plugin;
  int timeout_ms = 10000;
  CLI::Option* timeout_flag = nullptr;

  void add_to(CLI::App& command_app);
  bool given() const { return !command.empty() || !plugin.empty(); }
  // Replaces the scenario's recognizer when a flag was given (a given timeout alone changes the
  // scenario's own process's timeout).
  void apply(scenarios::ScenarioSpec& spec) const;
};

}  // namespace icub::cli
