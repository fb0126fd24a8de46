#include "cli/twin/generator_worker_command.hpp"

#include <spdlog/spdlog.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>

#include "cli/command_registry.hpp"
#include "common/error.hpp"
#include "datasets/generator_worker.hpp"

namespace icub::cli {

std::vector<std::string> generator_worker_command() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error)
    throw Error("cannot find this executable to start generator workers: " + error.message());
  std::vector<std::string> command{self.string()};
  if (spdlog::get_level() >= spdlog::level::err) command.emplace_back("--quiet");
  if (spdlog::get_level() <= spdlog::level::debug) command.emplace_back("--verbose");
  command.emplace_back("generator-worker");
  return command;
}

namespace {

void register_generator_worker(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "generator-worker",
      "One worker process of `generate --jobs N` (started by it; not for use by hand)");
  command->group("");  // hidden from --help
  command->callback([] {
    struct stat status {};
    if (::fstat(datasets::kGeneratorWorkerFd, &status) != 0 || !S_ISSOCK(status.st_mode))
      throw usage_error(
          "generator-worker is started by `generate --jobs N` with its socket on "
          "file descriptor " +
              std::to_string(datasets::kGeneratorWorkerFd) + "; it is not run by hand",
          "generator-worker");
    // The failure, if any, has gone to the parent, which reports it.
    const int code = datasets::serve_generator_worker(datasets::kGeneratorWorkerFd);
    if (code != 0) std::exit(code);
  });
}

const CommandRegistration registration{"generator-worker", register_generator_worker};

}  // namespace
}  // namespace icub::cli
