// Subcommand registration. Each tools/cli/<room>/*_command.cpp registers itself with a file-scope
//   const icub::cli::CommandRegistration registration{"name", register_function};
// so adding a command is one new file. Callbacks run during parsing and may throw icub::Error;
// main() turns errors into one line and an exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace icub::cli {

using CommandRegistrar = std::function<void(CLI::App& app)>;

struct CommandRegistration {
  // `sort_key` orders the commands in --help (their names, usually).
  CommandRegistration(std::string sort_key, CommandRegistrar registrar);
};

// Adds every registered command to `app`, in sort-key order.
void register_all_commands(CLI::App& app);

// The `bench` parent command (created on first use), under which `bench recognition`,
// `bench render`, ... are added.
CLI::App& bench_command(CLI::App& app);

}  // namespace icub::cli
