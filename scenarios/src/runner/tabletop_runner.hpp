// The table-top mode of the scenario runner, one command at a time: run_tabletop acts a whole
// script out; a rehearsal (scenarios/rehearsal.hpp) feeds it the commands as they are typed.
// Private to libscenarios.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runner/runner_context.hpp"
#include "scenarios/recognizer.hpp"
#include "scenarios/scenario_metrics.hpp"
#include "scenarios/tabletop_session.hpp"

namespace icub::scenarios {

class TabletopRunner {
 public:
  explicit TabletopRunner(RunContext& context);

  // Looks over the table once (candidate recall, the first timeline note).
  void start();
  // Acts one command out; its events go to the context's timeline. Returns what happened for
  // what/where/actions (the label said, the scene object chosen, "success"/"failure"; "" for
  // the others); a command that records an outcome is checked against it.
  std::string execute(const ScenarioCommand& command);
  // The metrics of everything executed so far.
  void finish();

  TabletopSession& table() { return table_; }
  const Recognizer& recognizer() const { return *recognizer_; }
  // Labels the teacher has named, and the label last said for each candidate id (live view).
  std::vector<std::string> named_labels() const;
  const std::vector<std::string>& candidate_answers() const { return candidate_answers_; }

 private:
  std::optional<Candidate> pointed_at(const std::string& object);
  std::string object_named(const ScenarioCommand& command, const std::string& label) const;
  FrameRecord record_view(const View& view, const std::string& truth, const std::string& answer);
  void name(const ScenarioCommand& command);
  void forget(const ScenarioCommand& command);
  std::optional<LearnerAnswer> classify(const ScenarioCommand& command, const cv::Mat& crop);
  std::string what(const ScenarioCommand& command);
  std::optional<Candidate> find(const ScenarioCommand& command, const std::string& label);
  std::string where(const ScenarioCommand& command);
  std::string act(const ScenarioCommand& command);
  void edit_table(const ScenarioCommand& command);
  std::string no_choice_reason() const;  // why find() chose no candidate

  RunContext& c_;
  std::unique_ptr<Recognizer> recognizer_;
  TabletopSession table_;
  std::map<std::string, std::string> named_;  // label → scene object the teacher named
  std::vector<RequestRecord> requests_;
  std::map<std::string, std::pair<int, int>> actions_;  // action → (successes, requests)
  int where_right_ = 0, where_total_ = 0;
  OutcomeTally outcomes_;
  bool unanswered_ = false;  // the last find() got no answer from the recognizer
  std::vector<std::string> candidate_answers_;
  LatencyTally latency_;
};

}  // namespace icub::scenarios
