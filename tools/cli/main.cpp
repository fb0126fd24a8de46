// icub-twin — the command line of the digital twin for iCub visual recognition.
#include <malloc.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "cli/command_registry.hpp"
#include "cli/number_flags.hpp"
#include "cli/version.hpp"
#include "common/error.hpp"
#include "common/json_errors.hpp"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadUsage = 2;

int fail(const std::string& message, int code) {
  std::cerr << "icub-twin: error: " << message << '\n';
  return code;
}

// A library's exception that no layer below turned into an icub::Error, in our words: the
// libraries' own tags and source paths ("OpenCV(4.6.0) /build/...: error: (-215:...)") say
// nothing to a user.
std::string describe(const std::exception& e) {
  if (const auto* cv_error = dynamic_cast<const cv::Exception*>(&e))
    return "image processing failed in " + cv_error->func + ": " + cv_error->err;
  if (const auto* fs_error = dynamic_cast<const std::filesystem::filesystem_error*>(&e)) {
    std::string text = "file system: " + fs_error->code().message();
    if (!fs_error->path1().empty()) text += ": '" + fs_error->path1().string() + "'";
    if (!fs_error->path2().empty()) text += ", '" + fs_error->path2().string() + "'";
    return text;
  }
  if (dynamic_cast<const std::bad_alloc*>(&e)) return "out of memory";
  if (dynamic_cast<const nlohmann::json::exception*>(&e))
    return "malformed JSON: " + icub::describe_json_error(e);
  return e.what();
}

}  // namespace

int main(int argc, char** argv) {
  // Frames are megabyte buffers made and freed many times a second. glibc serves blocks over
  // its mmap threshold with fresh pages, each a page fault; kept in the heap they are reused
  // (docs/tuning.md#large-buffers). 32 MiB is the largest threshold glibc accepts.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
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
    return fail(describe(e), kExitFailure);
  }
  return 0;
}
