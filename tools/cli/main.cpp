// icub-twin — the command line of the digital twin for iCub visual recognition.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/number_flags.hpp"
#include "cli/version.hpp"
#include "common/error.hpp"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadUsage = 2;

int fail(const char* message, int code) {
  std::cerr << "icub-twin: error: " << message << '\n';
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "icub-twin: a headless MuJoCo digital twin of the iCub and the visual recognition pipeline\n"
      "of 'Visual Recognition for Humanoid Robots' (dense SIFT, VQ/SC/LLC/BCE coding, "
      "max/MWL/MLCW\n"
      "pooling, linear SVMs). Run `icub-twin <command> --help` for each command.",
      "icub-twin"};
  app.set_version_flag("--version", std::string("icub-twin ") + ICUB_TWIN_VERSION +
                                        " (GL backend " + ICUB_TWIN_GL_BACKEND_NAME + ")");
  bool verbose = false;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "Log debug details to stderr");
  app.add_flag("-q,--quiet", quiet, "Log only errors");
  app.require_subcommand(1);
  // Logging is configured, and the number flags checked, before any subcommand callback runs.
  app.parse_complete_callback([&] {
    icub::cli::check_number_flags(app);
    auto logger = spdlog::stderr_color_mt("icub-twin");
    spdlog::set_default_logger(logger);
    spdlog::set_pattern("%^[%L]%$ %v");
    spdlog::set_level(verbose ? spdlog::level::debug
                              : (quiet ? spdlog::level::err : spdlog::level::info));
  });

  icub::cli::register_all_commands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what(), kExitBadUsage);
  } catch (const icub::Error& e) {
    return fail(e.what(), e.kind() == icub::Error::Kind::bad_usage ? kExitBadUsage : kExitFailure);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitFailure);
  }
  return 0;
}
