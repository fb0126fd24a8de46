// The table-top mode of the scenario runner (scenarios/scenario_runner.hpp): `name`, `what`,
// `where`, `forget`, the actions and the table edits over a TabletopSession.
#include "runner/tabletop_runner.hpp"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <sstream>

#include "scenarios/scenario_report.hpp"

namespace icub::scenarios {
namespace {

TabletopSessionOptions session_options(const ScenarioSpec& spec) {
  TabletopSessionOptions options;
  options.scene_path = spec.world.scene;
  options.seed = spec.seed;
  options.max_objects = spec.world.table_objects;
  options.grasp_weld = spec.world.grasp_weld;
  return options;
}

}  // namespace

TabletopRunner::TabletopRunner(RunContext& context)
    : c_(context),
      recognizer_(make_recognizer(context.spec)),
      table_(session_options(context.spec)) {
  const RecognizerDescription described = recognizer_->describe();
  c_.result.versions["recognizer"] =
      described.name + (described.version.empty() ? "" : " " + described.version);
}

void TabletopRunner::start() {
  const auto objects = table_.object_names();
  const auto first = table_.find_candidates();
  int found = 0;
  for (const auto& object : objects) {
    for (const auto& candidate : first) found += candidate.true_object == object;
  }
  c_.result.metrics["candidate_recall"] =
      objects.empty() ? 0.0 : static_cast<double>(found) / static_cast<double>(objects.size());
  c_.result.metrics["candidates_found"] = static_cast<double>(first.size());
  c_.event(table_.time(), "note",
           std::to_string(first.size()) + " candidates found for " +
               std::to_string(objects.size()) + " objects on the table");
}

std::string TabletopRunner::execute(const ScenarioCommand& command) {
  c_.clock = table_.time();
  std::string outcome;
  switch (command.kind) {
    case CommandKind::name:
      name(command);
      break;
    case CommandKind::forget:
      forget(command);
      break;
    case CommandKind::what:
      outcome = what(command);
      break;
    case CommandKind::where:
      outcome = where(command);
      break;
    case CommandKind::point:
    case CommandKind::touch:
    case CommandKind::push:
    case CommandKind::grasp:
      outcome = act(command);
      break;
    case CommandKind::place:
    case CommandKind::remove:
    case CommandKind::wait:
      edit_table(command);
      break;
    default:
      c_.fail(command, "not a command of the table-top mode");
  }
  outcomes_.check(c_, table_.time(), command, to_string(command.kind) + " " + command.label,
                  outcome);
  c_.clock = table_.time();
  return outcome;
}

std::vector<std::string> TabletopRunner::named_labels() const {
  std::vector<std::string> labels;
  for (const auto& [label, object] : named_) labels.push_back(label);
  return labels;
}

void TabletopRunner::edit_table(const ScenarioCommand& command) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(3);
  try {
    if (command.kind == CommandKind::place) {
      table_.place(command.object, command.x, command.y);
      text << "placed " << command.object << " at (" << command.x << ", " << command.y << ") m";
    } else if (command.kind == CommandKind::remove) {
      table_.remove(command.object);
      text << "removed " << command.object << " from the table";
    } else {
      table_.wait(command.seconds);
      text << "waited " << command.seconds << " s";
    }
  } catch (const Error& e) {
    c_.fail(command, e.message());
  }
  candidate_answers_.clear();
  c_.event(table_.time(), "table", text.str());
}

// The candidate the teacher points at: the one whose ground-truth overlap is `object`.
std::optional<Candidate> TabletopRunner::pointed_at(const std::string& object) {
  for (const Candidate& candidate : table_.find_candidates()) {
    if (candidate.true_object == object) return candidate;
  }
  return std::nullopt;
}

std::string TabletopRunner::object_named(const ScenarioCommand& command,
                                         const std::string& label) const {
  const auto found = named_.find(label);
  if (found == named_.end()) c_.fail(command, "'" + label + "' was never named");
  return found->second;
}

FrameRecord TabletopRunner::record_view(const View& view, const std::string& truth,
                                        const std::string& answer) {
  FrameRecord rec{view.time, truth, answer, answer, view.box, 0.0};
  c_.result.frames.push_back(rec);
  if (c_.options.video) {
    cv::Mat image = view.frame.clone();
    draw_overlay(image, rec);
    c_.result.video_frames.push_back(image);
  }
  return rec;
}

void TabletopRunner::name(const ScenarioCommand& command) {
  c_.event(c_.clock, "command", "name " + command.label + " (" + command.object + ")");
  const auto candidate = pointed_at(command.object);
  if (!candidate) {
    c_.event(table_.time(), "note", command.object + " is not among the candidates");
    return;
  }
  const View view = table_.look_at(*candidate);
  const FrameRecord rec = record_view(view, command.label, "");
  if (c_.want_picture()) {
    c_.result.pictures.push_back(
        annotated_picture(view.frame, rec, "name " + command.label + ": the view it learns"));
  }
  try {
    const LearnerUpdate update = recognizer_->teach(command.label, {view.crop});
    c_.event(table_.time(), "learn", command.label + ": one view, " + update.what);
  } catch (const Error& e) {
    c_.fail(command, e.message());
  }
  named_[command.label] = command.object;
}

void TabletopRunner::forget(const ScenarioCommand& command) {
  c_.event(c_.clock, "command", "forget " + command.label);
  try {
    recognizer_->forget(command.label);
  } catch (const Error& e) {
    c_.fail(command, e.message());
  }
  if (command.label == "all")
    named_.clear();
  else
    named_.erase(command.label);
}

std::optional<LearnerAnswer> TabletopRunner::classify(const ScenarioCommand& command,
                                                      const cv::Mat& crop) {
  try {
    auto answer = recognizer_->classify(crop);
    if (answer) latency_.add(answer->times);
    return answer;
  } catch (const Error& e) {
    c_.fail(command, e.message());
  }
}

std::string TabletopRunner::what(const ScenarioCommand& command) {
  const std::string object =
      command.object.empty() ? object_named(command, command.label) : command.object;
  c_.event(c_.clock, "command", "what (teacher points at " + object + ")");
  RequestRecord request;
  request.t_request = c_.clock;
  request.expected = command.expect;
  request.classes_known = recognizer_->classes();
  std::string said;
  const auto candidate = pointed_at(object);
  if (candidate) {
    const View view = table_.look_at(*candidate);
    request.t_in_view = view.time;
    const auto answer = classify(command, view.crop);
    said = answer ? answer->label : "";
    record_view(view, command.expect, said);
    if (answer) {
      request.first_answer = said;
      ++request.frames;
      request.frames_right += said == command.expect;
      if (said == command.expect) request.t_first_correct = view.time;
      c_.event(view.time, "answer", "what → " + said + " (expected " + command.expect + ")");
      candidate_answers_.assign(std::max<size_t>(candidate_answers_.size(), candidate->id + 1), "");
      candidate_answers_[candidate->id] = said;
    }
  } else {
    c_.event(table_.time(), "note", object + " is not among the candidates");
  }
  request.t_end = table_.time();
  requests_.push_back(request);
  return said;
}

// Looks at every candidate and returns the one whose crop scores highest for `label`.
std::optional<Candidate> TabletopRunner::find(const ScenarioCommand& command,
                                              const std::string& label) {
  std::optional<Candidate> best;
  float best_score = -std::numeric_limits<float>::infinity();
  unanswered_ = false;
  const std::vector<Candidate> candidates = table_.find_candidates();
  candidate_answers_.assign(candidates.size(), "");
  for (const Candidate& candidate : candidates) {
    const View view = table_.look_at(candidate);
    const auto answer = classify(command, view.crop);
    if (!answer) {  // e.g. a learner that answers from two labels on
      unanswered_ = true;
      return std::nullopt;
    }
    const auto labels = recognizer_->labels();
    const auto at = std::find(labels.begin(), labels.end(), label) - labels.begin();
    if (at >= static_cast<long>(labels.size())) c_.fail(command, "'" + label + "' is not known");
    record_view(view, candidate.true_object, answer->label);
    candidate_answers_[candidate.id] = answer->label;
    if (answer->scores[at] > best_score) {
      best_score = answer->scores[at];
      best = candidate;
    }
  }
  return best;
}

std::string TabletopRunner::where(const ScenarioCommand& command) {
  c_.event(c_.clock, "command", "where " + command.label);
  const std::string target = object_named(command, command.label);
  const auto chosen = find(command, command.label);
  const bool right = chosen && chosen->true_object == target;
  where_right_ += right;
  ++where_total_;
  std::ostringstream text;
  if (chosen) {
    text.precision(2);
    text << "where " << command.label << " → candidate " << chosen->id << " at ("
         << chosen->position.x() << ", " << chosen->position.y()
         << ") m: " << (right ? "right" : "wrong, it is " + chosen->true_object);
  } else {
    text << "where " << command.label << " → " << no_choice_reason();
  }
  c_.event(table_.time(), "answer", text.str());
  return chosen ? chosen->true_object : "";
}

std::string TabletopRunner::act(const ScenarioCommand& command) {
  const std::string action_name = to_string(command.kind);
  c_.event(c_.clock, "command", action_name + " " + command.label);
  const std::string target = object_named(command, command.label);
  const auto chosen = find(command, command.label);
  bool success = false;
  std::string detail = no_choice_reason();
  if (chosen) {
    const ActionResult result = table_.act(parse_action(action_name), *chosen);
    const bool right_object = chosen->true_object == target;
    success = result.success && right_object;
    detail = (right_object ? "" : "wrong object (" + chosen->true_object + "); ") + result.detail;
  }
  auto& [right, total] = actions_[action_name];
  right += success;
  ++total;
  c_.event(table_.time(), "action",
           action_name + " " + command.label + ": " + (success ? "success" : "failure") + " (" +
               detail + ")");
  return success ? "success" : "failure";
}

std::string TabletopRunner::no_choice_reason() const {
  if (!unanswered_) return "no candidate";
  return "no answer from the recognizer (it knows " + std::to_string(recognizer_->classes()) +
         " label(s))";
}

void TabletopRunner::finish() {
  ScenarioResult& result = c_.result;
  add_recognition_metrics(requests_, result);
  auto& m = result.metrics;
  if (where_total_ > 0) m["where_accuracy"] = static_cast<double>(where_right_) / where_total_;
  int right = 0, total = 0;
  for (const auto& [action, counts] : actions_) {
    m["action_success_rate." + action] = static_cast<double>(counts.first) / counts.second;
    right += counts.first;
    total += counts.second;
  }
  if (total > 0) m["action_success_rate"] = static_cast<double>(right) / total;
  m["action_requests"] = total;
  outcomes_.add_metrics(result);
  result.stage_latency_ms = latency_.mean_ms();
  for (const auto& [stage, ms] : result.stage_latency_ms) m["latency_ms." + stage] = ms;
  add_training_metrics(recognizer_->updates(), result);
}

void run_tabletop(RunContext& context) {
  TabletopRunner runner(context);
  runner.start();
  for (const ScenarioCommand& command : context.spec.script) runner.execute(command);
  runner.finish();
}

}  // namespace icub::scenarios
