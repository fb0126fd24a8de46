// Subcommand registration: each *_command.cpp adds its subcommands to the app. The callbacks run
// during parsing and may throw icub::Error; main() turns errors into one line and an exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace icub::cli {

void register_demo_command(CLI::App& app);

}  // namespace icub::cli
