#include "scenarios/scenario_runner.hpp"

#include <mujoco/mujoco.h>

#include <opencv2/core/version.hpp>

#include "runner/runner_context.hpp"
#include "scenarios/on_the_fly_learner.hpp"
#include "scenarios/scenario_report.hpp"

namespace icub::scenarios {

void add_training_metrics(const std::vector<LearnerUpdate>& updates, ScenarioResult& result) {
  double sum = 0;
  int count = 0;
  for (const LearnerUpdate& update : updates) {
    if (update.what == "deferred" || update.what == "nothing to learn") continue;
    if (update.what == "fit") {
      if (!result.metrics.contains("fit_ms")) result.metrics["fit_ms"] = update.wall_ms;
    }
    // The update that made it n classes (the fit or add_class), not a later add_examples of a
    // class shown again.
    const std::string made_n = "update_ms_class_" + std::to_string(update.classes_after);
    if (update.what != "forget" && !result.metrics.contains(made_n)) {
      result.metrics[made_n] = update.wall_ms;
    }
    sum += update.wall_ms;
    ++count;
  }
  if (count > 0) result.metrics["training_ms_per_update"] = sum / count;
  result.metrics["training_updates"] = count;
}

ScenarioResult run_scenario(ScenarioSpec spec, const RunOptions& options) {
  if (options.seed) set_seed(spec, *options.seed);
  ScenarioResult result;
  result.name = spec.name;
  result.scenario_file = spec.source_file;
  result.mode = to_string(spec.mode);
  result.seed = spec.seed;
  result.realtime = spec.realtime || options.realtime;
  result.scenario = to_json(spec);
  result.scenario["realtime"] = result.realtime;
  result.versions["mujoco"] = std::to_string(mj_version());
  result.versions["opencv"] = CV_VERSION;
  result.video_fps = spec.world.frame_rate;

  RunContext context{spec, options, result, result.realtime};
  switch (spec.mode) {
    case ScenarioMode::human:
    case ScenarioMode::robot:
      run_exploration(context);
      break;
    case ScenarioMode::tabletop:
      run_tabletop(context);
      break;
    case ScenarioMode::stability:
      run_stability(context);
      break;
  }
  result.metrics["simulated_s"] = context.clock;
  for (const CriterionSpec& criterion : spec.criteria) {
    CriterionResult c;
    c.metric = criterion.metric;
    c.op = criterion.op;
    c.value = criterion.value;
    c.units = criterion.units;
    result.criteria.push_back(c);
  }
  evaluate_criteria(result);
  return result;
}

}  // namespace icub::scenarios
