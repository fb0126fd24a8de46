// What `icub-twin run` and `icub-twin demo` share: running a scenario with progress on stderr,
// writing its report and video, and printing its verdict.
//
//   ScenarioResult r = run_and_report(spec, RunOptions{}, "out", "");   // out/report.json ...
//   print_criteria(r, std::cout);
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "cli/option_flags.hpp"
#include "scenarios/scenario_result.hpp"
#include "scenarios/scenario_runner.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::cli {

// The file fields the report functions name in their errors, and the flags that set them.
inline const std::vector<FlagAlias> kReportFlags{{"report_directory", "--report"},
                                                 {"video_file", "--video"},
                                                 {"junit_file", "--junit"},
                                                 {"baseline_file", "--baseline"},
                                                 {"new_baseline_file", "--write-baseline"}};

// Runs the scenario (progress lines on stderr unless options.progress is set), adds the CLI's
// version, writes DIR/report.* if `report_dir` is not empty and the video if `video_file` is not
// (options.video follows `video_file`).
scenarios::ScenarioResult run_and_report(const scenarios::ScenarioSpec& spec,
                                         scenarios::RunOptions options,
                                         const std::string& report_dir,
                                         const std::string& video_file);

// One line per criterion ("✓ voted_accuracy = 0.93 fraction, needs >= 0.8: success") and a verdict.
void print_criteria(const scenarios::ScenarioResult& result, std::ostream& out);

}  // namespace icub::cli
