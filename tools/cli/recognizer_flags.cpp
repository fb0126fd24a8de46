#include "cli/recognizer_flags.hpp"

#include "cli/path_checks.hpp"

namespace icub::cli {

void RecognizerFlags::add_to(CLI::App& app) {
  auto* command_flag = app.add_option(
      "--recognizer-command", command,
      "Test this recognizer instead of the built-in one: a shell command that speaks "
      "docs/recognizer-protocol.md, e.g. 'python3 my_recognizer.py'");
  app.add_option("--recognizer-plugin", plugin,
                 "Test this recognizer plugin (a shared library: scenarios/recognizer_plugin.hpp)")
      ->check(input_file())
      ->excludes(command_flag);
  timeout_flag = app.add_option("--recognizer-timeout-ms", timeout_ms,
                                "The longest wait for one reply of --recognizer-command (ms)")
                     ->check(CLI::Range(1, 600000));
}

void RecognizerFlags::apply(scenarios::ScenarioSpec& spec) const {
  if (!command.empty()) {
    spec.recognizer = {};
    // exec: the shell becomes the recognizer, so ending its process group ends it.
    spec.recognizer.command = {"/bin/sh", "-c", "exec " + command};
  } else if (!plugin.empty()) {
    spec.recognizer = {};
    spec.recognizer.plugin = plugin;
  }
  if (timeout_flag && timeout_flag->count() > 0) spec.recognizer.timeout_ms = timeout_ms;
}

}  // namespace icub::cli
