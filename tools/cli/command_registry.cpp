#include "cli/command_registry.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace icub::cli {
namespace {

// A function-local static: safe to use from other files' static initialisers.
std::vector<std::pair<std::string, CommandRegistrar>>& registrations() {
  static std::vector<std::pair<std::string, CommandRegistrar>> all;
  return all;
}

}  // namespace

CommandRegistration::CommandRegistration(std::string sort_key, CommandRegistrar registrar) {
  registrations().emplace_back(std::move(sort_key), std::move(registrar));
}

void register_all_commands(CLI::App& app) {
  auto all = registrations();
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [key, registrar] : all) registrar(app);
}

CLI::App& bench_command(CLI::App& app) {
  for (CLI::App* existing : app.get_subcommands([](CLI::App*) { return true; })) {
    if (existing->get_name() == "bench") return *existing;
  }
  CLI::App* bench = app.add_subcommand(
      "bench", "Measure speed: `bench recognition`, `bench render`, ... (JSON with --json)");
  bench->require_subcommand(1);
  return *bench;
}

}  // namespace icub::cli
