// The human and robot modes of the scenario runner, one command at a time: run_exploration acts
// a whole script out; a rehearsal (scenarios/rehearsal.hpp) feeds it the commands as they are
// typed. Private to libscenarios.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runner/runner_context.hpp"
#include "scenarios/answer_voting.hpp"
#include "scenarios/recognizer.hpp"
#include "scenarios/scenario_metrics.hpp"
#include "sim/exploration/exploration_session.hpp"

namespace icub::scenarios {

class ExplorationRunner {
 public:
  explicit ExplorationRunner(RunContext& context);

  // Acts one command out; `index` seeds its session (the command's place in the script).
  // Returns what happened for `what`: the last answer announced ("" for none, and for the
  // others); a command that records an outcome is checked against it.
  std::string execute(const ScenarioCommand& command, std::size_t index);
  void finish();

  // Called with every frame of a session as it is processed (the frame record holds the answer
  // and the vote so far), e.g. by a live view.
  std::function<void(const sim::Frame&, const FrameRecord&)> on_frame;
  const Recognizer& recognizer() const { return *recognizer_; }

 private:
  const sim::AcquisitionDay& day_for(const ScenarioCommand& command, bool training) const;
  std::unique_ptr<sim::ExplorationSession> session(const ScenarioCommand& command,
                                                   std::size_t index, bool training) const;
  void record(const sim::Frame& frame, const FrameRecord& record);
  void train(const ScenarioCommand& command, std::size_t index);
  void forget(const ScenarioCommand& command);
  std::string what(const ScenarioCommand& command, std::size_t index);

  RunContext& c_;
  std::unique_ptr<Recognizer> recognizer_;
  AnswerVoter voter_;
  LatencyTally latency_;
  std::vector<RequestRecord> requests_;
  double iou_sum_ = 0, normalized_msd_sum_ = 0;
  int iou_count_ = 0, processed_ = 0, dropped_ = 0;
  OutcomeTally outcomes_;
  double last_latency_ms_ = 0;
};

}  // namespace icub::scenarios
