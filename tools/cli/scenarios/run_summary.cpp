#include "cli/scenarios/run_summary.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "cli/version.hpp"
#include "scenarios/scenario_report.hpp"

namespace icub::cli {

scenarios::ScenarioResult run_and_report(const scenarios::ScenarioSpec& spec,
                                         scenarios::RunOptions options,
                                         const std::string& report_dir,
                                         const std::string& video_file) {
  options.video = !video_file.empty();  // the frames are kept only to be encoded
  if (!options.progress) {
    options.progress = [](const std::string& line) { spdlog::info("{}", line); };
  }
  spdlog::info("scenario {} ({} mode, {} commands, {})", spec.name, scenarios::to_string(spec.mode),
               spec.script.size(), spec.realtime || options.realtime ? "real time" : "lockstep");
  const auto start = std::chrono::steady_clock::now();
  scenarios::ScenarioResult result = scenarios::run_scenario(spec, options);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.versions["icub_twin"] = ICUB_TWIN_VERSION;
  result.metrics["wall_s"] = wall_s;
  spdlog::info("done: {:.1f} simulated s in {:.1f} wall s", result.metrics["simulated_s"], wall_s);
  if (!report_dir.empty()) {
    const scenarios::ReportFiles files = scenarios::write_report(result, report_dir);
    spdlog::info("report: {}", files.markdown.string());
  }
  if (!video_file.empty()) scenarios::write_video(result, video_file);
  return result;
}

void print_criteria(const scenarios::ScenarioResult& result, std::ostream& out) {
  for (const auto& criterion : result.criteria) {
    out << (criterion.success ? "  ok    " : "  FAIL  ") << scenarios::describe(criterion) << "\n";
  }
  const auto met = std::count_if(result.criteria.begin(), result.criteria.end(),
                                 [](const auto& c) { return c.success; });
  out << result.name << ": " << met << " of " << result.criteria.size() << " criteria met — "
      << (result.success() ? "success" : "failure") << "\n";
}

}  // namespace icub::cli
