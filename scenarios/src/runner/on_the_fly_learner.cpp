#include "scenarios/on_the_fly_learner.hpp"

#include <algorithm>
#include <chrono>

#include "common/error.hpp"

namespace icub::scenarios {
namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

}  // namespace

OnTheFlyLearner::OnTheFlyLearner(recognition::PipelineOptions options)
    : options_(std::move(options)) {
  options_.check();
}

std::vector<std::string> OnTheFlyLearner::labels() const {
  if (fitted()) return pipeline_->class_names();
  std::vector<std::string> labels;
  for (const auto& pending : pending_) labels.push_back(pending.label);
  return labels;
}

LearnerUpdate OnTheFlyLearner::teach(const std::string& label, const std::vector<cv::Mat>& crops) {
  if (label.empty() || label == "all")
    throw usage_error("not a usable label: '" + label + "'", "label");
  LearnerUpdate update;
  update.label = label;
  update.examples = static_cast<int>(crops.size());
  if (crops.empty()) {
    update.what = "nothing to learn";
    update.classes_after = classes();
    updates_.push_back(update);
    return update;
  }
  const auto start = Clock::now();
  if (!fitted()) {
    auto found = std::find_if(pending_.begin(), pending_.end(),
                              [&](const auto& entry) { return entry.label == label; });
    if (found == pending_.end()) found = pending_.insert(pending_.end(), {label, {}, {}});
    found->crops.insert(found->crops.end(), crops.begin(), crops.end());
    found->showings.insert(found->showings.end(), crops.size(), showings_++);
    update.what = "deferred";  // kept until the first question
  } else {
    const auto& names = pipeline_->class_names();
    const auto found = std::find(names.begin(), names.end(), label);
    if (found == names.end()) {
      pipeline_->add_class(label, crops);
      update.what = "add_class";
    } else {
      pipeline_->add_examples(
          crops, std::vector<int>(crops.size(), static_cast<int>(found - names.begin())));
      update.what = "add_examples";
    }
  }
  update.wall_ms = elapsed_ms(start);
  update.classes_after = classes();
  updates_.push_back(update);
  return update;
}

LearnerUpdate OnTheFlyLearner::forget(const std::string& label) {
  LearnerUpdate update;
  update.what = "forget";
  update.label = label;
  const auto start = Clock::now();
  if (label == "all") {
    pipeline_.reset();
    coder_.reset();
    pending_.clear();
  } else if (fitted()) {
    const auto& names = pipeline_->class_names();
    if (std::find(names.begin(), names.end(), label) == names.end()) {
      throw usage_error("cannot forget '" + label + "': it was never taught", "forget");
    }
    if (names.size() == 1) {
      pipeline_.reset();  // forgetting the only class is forgetting everything
      coder_.reset();
    } else {
      pipeline_->forget_class(label);
    }
  } else {
    const auto found = std::find_if(pending_.begin(), pending_.end(),
                                    [&](const auto& entry) { return entry.label == label; });
    if (found == pending_.end()) {
      throw usage_error("cannot forget '" + label + "': it was never taught", "forget");
    }
    pending_.erase(found);
  }
  update.wall_ms = elapsed_ms(start);
  update.classes_after = classes();
  updates_.push_back(update);
  return update;
}

void OnTheFlyLearner::fit_now() {
  std::vector<cv::Mat> images;
  std::vector<int> labels, groups;
  std::vector<std::string> names;
  for (const auto& pending : pending_) {
    images.insert(images.end(), pending.crops.begin(), pending.crops.end());
    labels.insert(labels.end(), pending.crops.size(), static_cast<int>(names.size()));
    groups.insert(groups.end(), pending.showings.begin(), pending.showings.end());
    names.push_back(pending.label);
  }
  const auto start = Clock::now();
  pipeline_ = std::make_unique<recognition::Pipeline>(options_);
  pipeline_->fit(images, labels, names, {}, groups);
  pending_.clear();
  sift_ = std::make_unique<recognition::DenseSift>(options_.sift);
  coder_ = recognition::make_coder(
      options_.coder, std::make_shared<const recognition::Dictionary>(pipeline_->dictionary()));
  LearnerUpdate update;
  update.what = "fit";
  update.label = "";
  for (const auto& name : names) update.label += (update.label.empty() ? "" : ",") + name;
  update.examples = static_cast<int>(images.size());
  update.classes_after = static_cast<int>(names.size());
  update.wall_ms = elapsed_ms(start);
  updates_.push_back(update);
}

bool OnTheFlyLearner::prepare() {
  if (fitted()) return true;
  if (pending_.size() < 2) return false;
  fit_now();
  return true;
}

std::optional<LearnerAnswer> OnTheFlyLearner::classify(const cv::Mat& crop) {
  if (!prepare()) return std::nullopt;
  LearnerAnswer answer;
  answer.z = pipeline_->represent(crop, &answer.times);
  const auto start = Clock::now();
  answer.scores = pipeline_->classifier().scores(*answer.z);
  Eigen::Index best = 0;
  answer.scores.maxCoeff(&best);
  answer.times.classify_ms = elapsed_ms(start);
  answer.index = static_cast<int>(best);
  answer.label = pipeline_->class_names()[best];
  return answer;
}

std::optional<recognition::Codes> OnTheFlyLearner::codes(const cv::Mat& crop) const {
  if (!coder_) return std::nullopt;
  return coder_->encode(sift_->compute(crop).values);
}

RecognizerDescription OnTheFlyLearner::describe() const {
  return {"icub-twin pipeline", ICUB_TWIN_VERSION, recognition::to_json(options_)};
}

}  // namespace icub::scenarios
