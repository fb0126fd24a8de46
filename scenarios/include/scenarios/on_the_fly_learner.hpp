// OnTheFlyLearner — the built-in Recognizer (recognizer.hpp): the teacher's commands (`train`,
// `name`, `forget`, `what`) over recognition::Pipeline's learning on the fly.
//
// The pipeline needs a dictionary (and, for MLCW/MWL, a fitted pooler) before it can represent
// anything, and a classifier needs two classes to mean anything. So the first crops are kept
// until the first question (`classify`) with at least two classes taught: then the pipeline is fit
// once on everything taught so far (dictionary, pooler, classifier; the crops of one `teach` are
// one group of the pooler's cross-fitting). After that every `teach` is
// an incremental update — add_examples for a known label, add_class for a new one — that
// represents only the new crops (old representations are kept by the classifier, never
// recomputed); `forget` drops a class (`all`: everything, the next question fits again).
// Each update's wall time is recorded.
//
//   OnTheFlyLearner learner(spec.pipeline);
//   learner.teach("mug", crops);  learner.teach("car", more_crops);
//   if (auto answer = learner.classify(crop)) use(answer->label, answer->times);
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "recognition/coder.hpp"
#include "recognition/dense_sift.hpp"
#include "recognition/pipeline.hpp"
#include "scenarios/recognizer.hpp"

namespace icub::scenarios {

class OnTheFlyLearner : public Recognizer {
 public:
  explicit OnTheFlyLearner(recognition::PipelineOptions options);

  LearnerUpdate teach(const std::string& label, const std::vector<cv::Mat>& crops) override;
  LearnerUpdate forget(const std::string& label) override;
  // Fits now if not fitted yet and two classes are taught; true if questions can be answered.
  bool prepare() override;
  // Prepares first; none while fewer than two classes are taught.
  std::optional<LearnerAnswer> classify(const cv::Mat& crop) override;
  // The codes of a crop over the fitted dictionary (shift-stability metrics); none before a fit.
  std::optional<recognition::Codes> codes(const cv::Mat& crop) const override;
  // Taught labels (classifier order once fitted).
  std::vector<std::string> labels() const override;
  RecognizerDescription describe() const override;
  const std::vector<LearnerUpdate>& updates() const override { return updates_; }

  bool fitted() const { return pipeline_ && pipeline_->trained(); }
  const recognition::Pipeline* pipeline() const { return pipeline_.get(); }  // none before a fit
  const recognition::PipelineOptions& options() const { return options_; }

 private:
  void fit_now();

  recognition::PipelineOptions options_;
  std::unique_ptr<recognition::Pipeline> pipeline_;
  // Before the first fit: the crops taught so far, per label in teaching order, each with the
  // number of the `teach` that showed it (the crops of one showing are one group for MLCW's
  // cross-fitting: recognition/pooling.hpp).
  struct PendingClass {
    std::string label;
    std::vector<cv::Mat> crops;
    std::vector<int> showings;
  };
  std::vector<PendingClass> pending_;
  int showings_ = 0;
  std::unique_ptr<recognition::DenseSift> sift_;
  std::unique_ptr<recognition::Coder> coder_;
  std::vector<LearnerUpdate> updates_;
};

}  // namespace icub::scenarios
