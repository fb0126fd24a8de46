// The human and robot modes of the scenario runner (scenarios/scenario_runner.hpp): `train`,
// `what` and `forget` over exploration sessions of the twin.
#include "runner/exploration_runner.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "scenarios/scenario_report.hpp"

namespace icub::scenarios {
namespace {

std::string format(double value, int decimals = 2) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

// " (expected mug)", or nothing for an object shown without an expected answer.
std::string expected_text(const ScenarioCommand& command) {
  return command.expect.empty() ? "" : " (expected " + command.expect + ")";
}

}  // namespace

ExplorationRunner::ExplorationRunner(RunContext& context)
    : c_(context), recognizer_(make_recognizer(context.spec)), voter_(context.spec.voting) {
  const RecognizerDescription described = recognizer_->describe();
  c_.result.versions["recognizer"] =
      described.name + (described.version.empty() ? "" : " " + described.version);
}

std::string ExplorationRunner::execute(const ScenarioCommand& command, std::size_t index) {
  std::string outcome;
  switch (command.kind) {
    case CommandKind::train:
      train(command, index);
      break;
    case CommandKind::what:
      outcome = what(command, index);
      break;
    case CommandKind::forget:
      forget(command);
      break;
    default:
      c_.fail(command, "not a command of the " + to_string(c_.spec.mode) + " mode");
  }
  outcomes_.check(c_, c_.clock, command, "what " + command.object, outcome);
  return outcome;
}

const sim::AcquisitionDay& ExplorationRunner::day_for(const ScenarioCommand& command,
                                                      bool training) const {
  const auto& world = c_.spec.world;
  if (command.day) return *command.day == 2 ? *world.test_day : world.day;
  return training || !world.test_day ? world.day : *world.test_day;
}

std::unique_ptr<sim::ExplorationSession> ExplorationRunner::session(const ScenarioCommand& command,
                                                                    std::size_t index,
                                                                    bool training) const {
  const sim::SessionCommon common{
      .scene_path = c_.spec.world.scene,
      .object = command.object,
      .seed = session_seed(c_.spec.seed, index),
      .day = day_for(command, training),
      .duration_s = command.seconds,
      .outputs = {.frame_rate = c_.spec.world.frame_rate},
  };
  if (c_.spec.mode == ScenarioMode::human) return sim::make_human_session({.common = common});
  return sim::make_robot_session(
      {.common = common, .calibration_error_px = c_.spec.world.calibration_error_px});
}

// Bookkeeping common to every frame: IoU, the frame record, the video.
void ExplorationRunner::record(const sim::Frame& frame, const FrameRecord& record) {
  if (frame.box_detected && frame.box_true) {
    iou_sum_ += frame.iou;
    ++iou_count_;
  }
  c_.result.frames.push_back(record);
  if (on_frame) on_frame(frame, record);
  if (c_.options.video) {
    cv::Mat image = frame.rgb.clone();
    draw_overlay(image, record);
    c_.result.video_frames.push_back(image);
  }
}

void ExplorationRunner::train(const ScenarioCommand& command, std::size_t index) {
  c_.event(
      c_.clock, "command",
      "train " + command.label + " (" + command.object + ", " + format(command.seconds, 1) + " s)");
  c_.log("train " + command.label + ": showing " + command.object);
  auto shown = session(command, index, true);
  std::vector<cv::Mat> crops;
  double busy_until = -std::numeric_limits<double>::infinity();
  bool pictured = false;
  while (!shown->done()) {
    const sim::Frame frame = shown->next_frame();
    const double t = c_.clock + frame.t;
    FrameRecord rec{t, command.label, "", "", frame.box_detected, frame.iou};
    if (!frame.crop.empty()) {
      if (!c_.realtime || t >= busy_until) {
        crops.push_back(frame.crop);
        busy_until = t + last_latency_ms_ / 1000.0;
      } else {
        ++dropped_;
      }
      if (!pictured && c_.want_picture() && frame.box_detected) {
        c_.result.pictures.push_back(annotated_picture(
            frame.rgb, rec, "train " + command.label + ": the box the crops come from"));
        pictured = true;
      }
    }
    record(frame, rec);
  }
  c_.clock += command.seconds;
  LearnerUpdate update;
  try {
    update = recognizer_->teach(command.label, crops);
  } catch (const Error& e) {
    c_.fail(command, e.message());
  }
  c_.event(c_.clock, "learn",
           command.label + ": " + std::to_string(crops.size()) + " crops, " + update.what +
               (update.what == "deferred" ? " until the first question"
                                          : " in " + format(update.wall_ms, 1) + " ms"));
}

void ExplorationRunner::forget(const ScenarioCommand& command) {
  c_.event(c_.clock, "command", "forget " + command.label);
  try {
    const LearnerUpdate update = recognizer_->forget(command.label);
    c_.event(
        c_.clock, "learn",
        "forgot " + command.label + ", " + std::to_string(update.classes_after) + " classes left");
  } catch (const Error& e) {
    c_.fail(command, e.message());
  }
}

std::string ExplorationRunner::what(const ScenarioCommand& command, std::size_t index) {
  c_.event(c_.clock, "command",
           "what (" + command.object + " shown" +
               (command.expect.empty() ? "" : ", expected " + command.expect) + ")");
  c_.log("what: showing " + command.object + ", expecting " + command.expect);
  const std::size_t updates_before = recognizer_->updates().size();
  try {
    recognizer_->prepare();
  } catch (const Error& e) {
    c_.fail(command, e.message());
  }
  for (std::size_t i = updates_before; i < recognizer_->updates().size(); ++i) {
    const LearnerUpdate& u = recognizer_->updates()[i];
    c_.event(c_.clock, "learn",
             "fit (dictionary, pooler, classifier) on " + std::to_string(u.examples) +
                 " crops of " + std::to_string(u.classes_after) + " classes in " +
                 format(u.wall_ms, 0) + " ms");
  }
  RequestRecord request;
  request.t_request = c_.clock;
  request.expected = command.expect;
  request.classes_known = recognizer_->classes();
  voter_.reset();
  std::optional<std::string> announced;
  std::optional<recognition::Codes> previous_codes;
  recognition::Representation previous_z;
  double busy_until = -std::numeric_limits<double>::infinity();
  auto shown = session(command, index, false);
  while (!shown->done()) {
    const sim::Frame frame = shown->next_frame();
    const double t = c_.clock + frame.t;
    if (frame.box_true && !request.t_in_view) request.t_in_view = t;
    FrameRecord rec{t, command.expect, "", "", frame.box_detected, frame.iou};
    double t_answer = t;
    if (frame.crop.empty()) {
      voter_.push("");  // nothing detected: a vote for no label
    } else if (c_.realtime && t < busy_until) {
      ++dropped_;  // the pipeline is still busy with an earlier frame
    } else {
      const auto answer = recognizer_->classify(frame.crop);
      if (!answer) {
        voter_.push("");
      } else {
        latency_.add(answer->times);
        ++processed_;
        last_latency_ms_ = answer->times.total_ms();
        if (c_.realtime) t_answer = t + last_latency_ms_ / 1000.0;
        busy_until = t_answer;
        rec.predicted = answer->label;
        ++request.frames;
        request.frames_right += answer->label == command.expect;
        voter_.push(answer->label);
        std::optional<recognition::Codes> codes = recognizer_->codes(frame.crop);
        if (codes && answer->z && previous_codes && previous_codes->cols() == codes->cols()) {
          const CodePairStability s = compare_consecutive_codes(*previous_codes, *codes);
          const double cosine = cosine_similarity(previous_z, *answer->z);
          c_.result.stability.push_back({t, s.msd, s.support_overlap, cosine});
          normalized_msd_sum_ += s.normalized_msd;
        }
        previous_codes = std::move(codes);
        if (answer->z) previous_z = *answer->z;
      }
    }
    const auto said = voter_.current();
    rec.voted = said.value_or("");
    if (said && said != announced) {
      announced = said;
      c_.event(t_answer, "answer", "what → " + *said + expected_text(command));
      if (!request.first_answer) request.first_answer = *said;
      if (*said == command.expect && !request.t_first_correct) {
        request.t_first_correct = t_answer;
      }
      if (c_.want_picture()) {
        c_.result.pictures.push_back(annotated_picture(
            frame.rgb, rec,
            "what (" + command.object + "): said " + *said + " at " + format(t_answer) + " s"));
      }
    }
    record(frame, rec);
  }
  c_.clock += command.seconds;
  request.t_end = c_.clock;
  if (!announced) c_.event(c_.clock, "answer", "what → no stable answer" + expected_text(command));
  requests_.push_back(request);
  return announced.value_or("");
}

void ExplorationRunner::finish() {
  ScenarioResult& result = c_.result;
  add_recognition_metrics(requests_, result);
  auto& m = result.metrics;
  m["frames_processed"] = processed_;
  m["frames_dropped_fraction"] =
      processed_ + dropped_ > 0 ? static_cast<double>(dropped_) / (processed_ + dropped_) : 0.0;
  if (iou_count_ > 0) m["detection_iou_mean"] = iou_sum_ / iou_count_;
  result.stage_latency_ms = latency_.mean_ms();
  for (const auto& [stage, ms] : result.stage_latency_ms) m["latency_ms." + stage] = ms;
  if (!result.stability.empty()) {
    double msd = 0, overlap = 0, cosine = 0;
    for (const auto& s : result.stability) {
      msd += s.msd;
      overlap += s.support_overlap;
      cosine += s.cosine;
    }
    const double n = static_cast<double>(result.stability.size());
    m["code_msd_mean"] = msd / n;
    m["code_normalized_msd_mean"] = normalized_msd_sum_ / n;
    m["code_support_overlap_mean"] = overlap / n;
    m["representation_cosine_mean"] = cosine / n;
  }
  // Incremental learning: frame accuracy of the requests asked while n classes were known.
  std::map<int, std::pair<int, int>> by_classes;
  for (const auto& request : requests_) {
    by_classes[request.classes_known].first += request.frames_right;
    by_classes[request.classes_known].second += request.frames;
  }
  for (const auto& [classes, counts] : by_classes) {
    if (counts.second > 0) {
      m["accuracy_after_class_" + std::to_string(classes)] =
          static_cast<double>(counts.first) / counts.second;
    }
  }
  outcomes_.add_metrics(result);
  add_training_metrics(recognizer_->updates(), result);
}

void run_exploration(RunContext& context) {
  ExplorationRunner runner(context);
  for (std::size_t i = 0; i < context.spec.script.size(); ++i)
    runner.execute(context.spec.script[i], i);
  runner.finish();
}

}  // namespace icub::scenarios
