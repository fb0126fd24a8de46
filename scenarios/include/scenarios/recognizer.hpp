// Recognizer — the system under test: what the teacher's commands need from a recognizer
// (`train`/`name` → teach, `forget`, `what`/`where` → classify). The runners, the table-top
// session and the metrics talk to this interface only, so any recognizer can be tested:
//   - the built-in pipeline (OnTheFlyLearner, on_the_fly_learner.hpp);
//   - an external process speaking the line protocol of docs/recognizer-protocol.md
//     (`recognizer: {command: [...]}` in a scenario file, `--recognizer-command` on run/demo).
//
//   std::unique_ptr<Recognizer> recognizer = make_recognizer(spec);
//   recognizer->teach("mug", crops);  recognizer->teach("car", more_crops);
//   if (auto answer = recognizer->classify(crop)) use(answer->label, answer->times.total_ms());
#pragma once

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "recognition/coder.hpp"
#include "recognition/pipeline.hpp"

namespace icub::scenarios {

struct ScenarioSpec;

struct LearnerUpdate {
  std::string what;  // "fit", "add_class", "add_examples", "forget", "deferred", "teach"
  std::string label;
  int examples = 0;       // crops in this update (fit: all crops)
  int classes_after = 0;  // classes the recognizer knows afterwards
  double wall_ms = 0;     // measured on the twin's side
};

struct LearnerAnswer {
  std::string label;
  int index = -1;          // in labels()
  Eigen::VectorXf scores;  // in labels() order (empty if the recognizer gives none)
  // The representation the label was computed from, when the recognizer gives one (the
  // stability metrics compare consecutive ones; without it they are "n/a").
  std::optional<recognition::Representation> z;
  // Wall ms per stage; a recognizer that does not report stages puts its whole compute time,
  // measured on the twin's side, in classify_ms.
  recognition::StageTimes times;
};

// What a recognizer says about itself, for the report.
struct RecognizerDescription {
  std::string name;
  std::string version;
  nlohmann::json settings = nlohmann::json::object();
};

class Recognizer {
 public:
  virtual ~Recognizer() = default;

  // Teaches `label` from crops (a new label or more examples of a known one).
  virtual LearnerUpdate teach(const std::string& label, const std::vector<cv::Mat>& crops) = 0;
  // Forgets one label, or every label with "all"; a label never taught is an icub::Error.
  virtual LearnerUpdate forget(const std::string& label) = 0;
  // Gets ready to answer (the built-in pipeline fits here); true if questions can be answered.
  virtual bool prepare() = 0;
  // None while the recognizer cannot answer yet (fewer than two labels taught).
  virtual std::optional<LearnerAnswer> classify(const cv::Mat& crop) = 0;
  // The codes of a crop, for the shift-stability metrics; none if the recognizer has none.
  virtual std::optional<recognition::Codes> codes(const cv::Mat& crop) const = 0;
  virtual std::vector<std::string> labels() const = 0;
  virtual RecognizerDescription describe() const = 0;
  // Every update so far, in order (the training metrics).
  virtual const std::vector<LearnerUpdate>& updates() const = 0;

  int classes() const { return static_cast<int>(labels().size()); }
};

// The recognizer a scenario names: an external process when spec.recognizer has a command,
// the built-in pipeline with spec.pipeline otherwise.
std::unique_ptr<Recognizer> make_recognizer(const ScenarioSpec& spec);

}  // namespace icub::scenarios
