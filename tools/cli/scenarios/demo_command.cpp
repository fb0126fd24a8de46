// `icub-twin demo`: the README's main job — the shipped on-the-fly human-mode scenario
// (scenarios/on-the-fly-human.yaml) end to end: a demonstrator shows the robot objects, the
// robot tracks them with its motion detector and learns them on the fly, then names them when
// they are shown again (answers voted over 15 frames). Prints a short summary and the report path.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "cli/recognizer_flags.hpp"
#include "cli/scenarios/run_summary.hpp"
#include "common/error.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::cli {
namespace {

struct DemoArguments {
  std::string report_dir = "demo-report";
  std::string scenario;  // empty: the shipped on-the-fly-human scenario
  std::optional<std::uint64_t> seed;
  bool realtime = false;
  RecognizerFlags recognizer;
  std::string video;
};

std::string percent(const scenarios::ScenarioResult& result, const std::string& metric) {
  const auto found = result.metrics.find(metric);
  if (found == result.metrics.end()) return "n/a";
  return fmt::format("{:.0f}%", 100 * found->second);
}

std::string seconds(const scenarios::ScenarioResult& result, const std::string& metric) {
  const auto found = result.metrics.find(metric);
  if (found == result.metrics.end()) return "n/a";
  return fmt::format("{:.2f} s", found->second);
}

void run_demo(const DemoArguments& arguments) {
  // The default folder is not seen by the flag's check, which runs on given values only.
  std::string report_dir = arguments.report_dir;
  if (const std::string problem = output_directory()(report_dir); !problem.empty())
    throw usage_error(problem, "--report");
  const std::string path = arguments.scenario.empty()
                               ? (std::filesystem::path(scenarios::shipped_scenarios_directory()) /
                                  "on-the-fly-human.yaml")
                                     .string()
                               : arguments.scenario;
  scenarios::ScenarioSpec spec = scenarios::load_scenario_spec(path);
  arguments.recognizer.apply(spec);
  spdlog::info("demo: a demonstrator shows the iCub twin {} objects; it learns each on the fly",
               spec.world.objects.size());
  spdlog::info("(dense SIFT, {} coding, {} pooling, incremental classifier), then names them",
               recognition::to_string(spec.pipeline.coder.type),
               recognition::to_string(spec.pipeline.pooling.type));
  scenarios::RunOptions options;
  options.realtime = arguments.realtime;
  options.seed = arguments.seed;
  const scenarios::ScenarioResult result =
      run_and_report(spec, options, arguments.report_dir, arguments.video);

  std::cout << "demo (" << result.name << ", " << (result.realtime ? "real time" : "lockstep")
            << "): " << fmt::format("{:.1f}", result.metrics.at("simulated_s")) << " simulated s, "
            << static_cast<int>(result.frames.size()) << " eye frames\n";
  std::cout << "  frames named right " << percent(result, "frame_accuracy") << ", voted answers "
            << percent(result, "voted_accuracy") << ", first answers right "
            << percent(result, "request_accuracy") << "\n";
  std::cout << "  reaction time mean " << seconds(result, "reaction_time_mean_s") << ", max "
            << seconds(result, "reaction_time_max_s") << "; detection IoU "
            << percent(result, "detection_iou_mean") << "\n";
  for (const auto& event : result.timeline) {
    if (event.kind == "answer")
      std::cout << fmt::format("  t={:6.2f} s  ", event.t) << event.text << "\n";
  }
  print_criteria(result, std::cout);
  std::cout << "report: " << (std::filesystem::path(arguments.report_dir) / "report.md").string()
            << " (and report.json)\n";
  if (!result.success()) {
    throw Error("the demo scenario did not meet its criteria (see the report)").file(path);
  }
}

void register_demo_command(CLI::App& app) {
  auto arguments = std::make_shared<DemoArguments>();
  auto* command = app.add_subcommand(
      "demo",
      "The main end-to-end job, headless: runs scenarios/on-the-fly-human.yaml — a demonstrator\n"
      "shows the iCub twin objects, the robot tracks them with its motion detector, learns them\n"
      "on the fly and names them when shown again (answers voted over 15 frames). Prints a\n"
      "summary; writes report.json, report.md and pictures to --report.");
  command->add_option("--report", arguments->report_dir, "Directory for the report")
      ->capture_default_str()
      ->check(output_directory());
  command
      ->add_option("--scenario", arguments->scenario,
                   "Another scenario file (default: the shipped on-the-fly-human)")
      ->check(input_file());
  command->add_option("--seed", arguments->seed, "Replaces the scenario's seed");
  arguments->recognizer.add_to(*command);
  command->add_flag("--realtime", arguments->realtime, "Real-time mode (drops frames)");
  command->add_option("--video", arguments->video, "MP4 of the eye stream with overlays")
      ->check(output_file());
  command->callback([arguments] { naming_flags(kReportFlags, [&] { run_demo(*arguments); }); });
}

const CommandRegistration registration{"demo", register_demo_command};

}  // namespace
}  // namespace icub::cli
