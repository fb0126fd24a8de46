// `icub-twin run SCENARIO.yaml`: acts a scenario file out in the twin
// (scenarios/scenario_runner.hpp) and judges it: exit 0 iff every criterion succeeds (and, with
// --baseline, no metric regressed). Writes report.json/report.md with pictures (--report), JUnit
// XML (--junit), a video (--video), a new baseline (--write-baseline).
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "cli/recognizer_flags.hpp"
#include "cli/scenarios/run_summary.hpp"
#include "cli/version.hpp"
#include "common/error.hpp"
#include "scenarios/scenario_report.hpp"
#include "scenarios/scenario_runner.hpp"
#include "sim/objects/user_objects.hpp"

namespace icub::cli {
namespace {

struct RunArguments {
  std::string scenario;
  std::string report_dir;
  std::string baseline;
  std::string write_baseline;
  std::string junit;
  std::string video;
  bool realtime = false;
  RecognizerFlags recognizer;
  std::optional<std::uint64_t> seed;
  std::string objects;  // a user-object folder the scenario's scene may name
};

void run(const RunArguments& arguments) {
  if (!arguments.objects.empty()) sim::use_user_objects(arguments.objects);
  scenarios::ScenarioSpec spec = scenarios::load_scenario_spec(arguments.scenario);
  arguments.recognizer.apply(spec);
  // Read before the run, so that a malformed baseline is refused before the work starts.
  std::optional<scenarios::Baseline> baseline;
  if (!arguments.baseline.empty()) baseline = scenarios::read_baseline(arguments.baseline);
  scenarios::RunOptions options;
  options.realtime = arguments.realtime;
  options.seed = arguments.seed;
  const scenarios::ScenarioResult result =
      run_and_report(spec, options, arguments.report_dir, arguments.video);
  if (!arguments.junit.empty()) scenarios::write_junit(result, arguments.junit);
  if (!arguments.write_baseline.empty()) {
    scenarios::write_baseline(result, arguments.write_baseline);
    std::cout << "baseline: " << arguments.write_baseline << "\n";
  }
  std::vector<scenarios::Regression> regressions;
  if (!arguments.baseline.empty()) {
    regressions = scenarios::find_regressions(result, *baseline);
    for (const auto& regression : regressions)
      std::cout << "regression: " << regression.message << "\n";
    if (regressions.empty()) std::cout << "baseline " << arguments.baseline << ": no regression\n";
  }
  print_criteria(result, std::cout);
  const int failed = static_cast<int>(std::count_if(result.criteria.begin(), result.criteria.end(),
                                                    [](const auto& c) { return !c.success; }));
  if (!result.success() || !regressions.empty()) {
    std::string message = "scenario '" + result.name + "' failed:";
    if (result.criteria.empty()) message += " it has no criteria;";
    if (failed > 0)
      message += " " + std::to_string(failed) + " of " + std::to_string(result.criteria.size()) +
                 " criteria not met;";
    if (!regressions.empty()) {
      message += " " + std::to_string(regressions.size()) +
                 " metric(s) regressed (first: " + regressions.front().metric + ");";
    }
    message.pop_back();
    throw Error(message).file(arguments.scenario);
  }
}

void register_run_command(CLI::App& app) {
  auto arguments = std::make_shared<RunArguments>();
  auto* command = app.add_subcommand(
      "run",
      "Acts a scenario file (scenarios/*.yaml: the world, the mode, the teacher's script, the\n"
      "criteria) out in the twin: the robot learns on the fly and answers; every event is\n"
      "time-stamped. Exit code 0 iff every criterion succeeds (and no metric regressed against\n"
      "--baseline), 1 otherwise, 2 for bad usage.");
  command->add_option("scenario", arguments->scenario, "Scenario YAML file")
      ->required()
      ->check(input_file());
  command
      ->add_option("--report", arguments->report_dir,
                   "Directory for report.json, report.md and pictures")
      ->check(output_directory());
  command
      ->add_option("--baseline", arguments->baseline,
                   "Baseline JSON to compare the metrics with (a regression fails the run)")
      ->check(input_file());
  command
      ->add_option("--write-baseline", arguments->write_baseline,
                   "Store this run's metrics as a baseline JSON")
      ->check(output_file());
  command->add_option("--junit", arguments->junit, "JUnit XML file, one test case per criterion")
      ->check(output_file());
  command->add_flag("--realtime", arguments->realtime,
                    "Real-time mode: frames the pipeline is too slow for are dropped and compute "
                    "latency counts in reaction times");
  command->add_option("--video", arguments->video, "MP4 of the eye stream with overlays")
      ->check(output_file());
  command->add_option("--seed", arguments->seed, "Replaces the scenario's seed");
  command->add_option("--objects", arguments->objects,
                      "A folder of your own objects the scenario may name (docs/objects.md)");
  arguments->recognizer.add_to(*command);
  command->callback([arguments] { naming_flags(kReportFlags, [&] { run(*arguments); }); });
}

const CommandRegistration registration{"run", register_run_command};

}  // namespace
}  // namespace icub::cli
