// Scenario runner — acts a scenario file (scenarios/scenario_spec.hpp) out in the twin and fills
// a ScenarioResult (scenarios/scenario_result.hpp) for the reports (scenarios/scenario_report.hpp).
//
// Modes:
//  - human / robot: every `train <label>` is an exploration session
//  (sim/exploration/exploration_session.hpp)
//    of the label's object for the given seconds; its crops are taught to the OnTheFlyLearner
//    (scenarios/on_the_fly_learner.hpp: learning on the fly, no old representation recomputed).
//    Every `what` is another session of the object shown: each frame's crop is classified, the
//    frame answers are voted (scenarios/answer_voting.hpp: 15 frames, share ≥ 0.75) and the
//    announced answers are time-stamped; `forget` drops a label.
//  - table-top: a TabletopSession (scenarios/tabletop_session.hpp). `name <label>` — the teacher
//    points at a scene object (the image candidate whose ground-truth overlap is that object:
//    emulating the teacher's finger, never used to *find* candidates) and the robot learns its
//    crop from that one viewpoint; `what` names the candidate the teacher points at; `where`
//    and `point|touch|push|grasp <label>` look at every candidate, pick the one whose crop scores
//    highest for the label, and act on it; success = the right object *and* the physical test.
//  - stability: the paper's coder comparison (Fig. 5) on twin frames: human-mode sessions of the
//    listed objects, a dictionary learned on their crops, then per coder the grid-shift stability
//    (recognition/stability.hpp) and the stability between consecutive frames.
// Timing: lockstep (default) — every frame is processed, an answer is available at its frame's
// time, the run is deterministic. Real-time (`realtime`) — the pipeline is busy for the measured
// wall time of each frame it processes; frames arriving while it is busy are dropped, and an
// answer is available only after the compute latency (so latency counts in reaction time).
// Training-crop selection in real time uses the latest measured per-frame latency (the crops are
// represented when taught).
//
//   ScenarioSpec spec = load_scenario_spec("scenarios/on-the-fly-human.yaml");
//   ScenarioResult result = run_scenario(spec, RunOptions{.realtime = false});
//   evaluate_criteria(result);  // scenario_report.hpp (run_scenario already does this)
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "scenarios/scenario_result.hpp"
#include "scenarios/scenario_spec.hpp"

namespace icub::scenarios {

struct RunOptions {
  bool realtime = false;              // OR-ed with the scenario file's `realtime`
  std::optional<std::uint64_t> seed;  // replaces the scenario's seed
  bool video = false;                 // keep the annotated eye stream in result.video_frames
  int max_pictures = 12;              // annotated frames kept for the report
  std::function<void(const std::string&)> progress;  // one line per command, for logs
};

// Runs the scenario, computes its metrics and evaluates its criteria. Throws icub::Error for a
// script that cannot be acted out (naming the scenario file and the command's line).
ScenarioResult run_scenario(ScenarioSpec spec, const RunOptions& options = {});

}  // namespace icub::scenarios
