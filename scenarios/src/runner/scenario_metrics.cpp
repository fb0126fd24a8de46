#include "scenarios/scenario_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "recognition/stability.hpp"

namespace icub::scenarios {

void AccuracyTally::remember(const std::string& label) {
  if (std::find(order_.begin(), order_.end(), label) == order_.end()) order_.push_back(label);
}

void AccuracyTally::add(const std::string& truth, const std::string& answer) {
  ++total_;
  const bool right = truth == answer;
  right_ += right;
  auto& [class_right, class_total] = per_class_[truth];
  class_right += right;
  ++class_total;
  ++pairs_[{truth, answer}];
  remember(truth);
}

std::optional<double> AccuracyTally::accuracy() const {
  if (total_ == 0) return std::nullopt;
  return static_cast<double>(right_) / total_;
}

std::map<std::string, double> AccuracyTally::per_class() const {
  std::map<std::string, double> accuracy;
  for (const auto& [label, counts] : per_class_) {
    accuracy[label] = static_cast<double>(counts.first) / counts.second;
  }
  return accuracy;
}

std::vector<std::string> AccuracyTally::labels() const {
  std::vector<std::string> labels = order_;
  for (const auto& [pair, count] : pairs_) {
    if (std::find(labels.begin(), labels.end(), pair.second) == labels.end()) {
      labels.push_back(pair.second);
    }
  }
  return labels;
}

std::vector<std::vector<int>> AccuracyTally::confusion(
    const std::vector<std::string>& labels) const {
  std::vector<std::vector<int>> counts(labels.size(), std::vector<int>(labels.size(), 0));
  auto index = [&](const std::string& label) {
    return std::find(labels.begin(), labels.end(), label) - labels.begin();
  };
  for (const auto& [pair, count] : pairs_) {
    const auto t = index(pair.first), a = index(pair.second);
    if (t < static_cast<long>(labels.size()) && a < static_cast<long>(labels.size())) {
      counts[t][a] += count;
    }
  }
  return counts;
}

std::optional<double> reaction_time(const RequestRecord& request) {
  if (!request.t_first_correct) return std::nullopt;
  const double start = std::max(request.t_request, request.t_in_view.value_or(request.t_request));
  return std::max(0.0, *request.t_first_correct - start);
}

CodePairStability compare_consecutive_codes(const recognition::Codes& a,
                                            const recognition::Codes& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    throw Error("codes of consecutive crops differ in shape (crops of different sizes?)")
        .field("codes");
  }
  CodePairStability mean;
  if (a.cols() == 0) return mean;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const recognition::CodeStability s = recognition::compare_codes(a, i, b, i);
    mean.msd += s.msd;
    mean.normalized_msd += s.normalized_msd;
    mean.support_overlap += s.support_overlap;
  }
  mean.msd /= static_cast<double>(a.cols());
  mean.normalized_msd /= static_cast<double>(a.cols());
  mean.support_overlap /= static_cast<double>(a.cols());
  return mean;
}

double cosine_similarity(const recognition::Representation& a,
                         const recognition::Representation& b) {
  if (a.size() != b.size()) throw Error("representations differ in length").field("representation");
  const double na = a.norm(), nb = b.norm();
  if (na == 0 || nb == 0) return 0;
  return static_cast<double>(a.dot(b)) / (na * nb);
}

double flicker_per_second(const std::vector<std::string>& labels, double seconds) {
  if (seconds <= 0) return 0;
  int changes = 0;
  const std::string* previous = nullptr;
  for (const auto& label : labels) {
    if (label.empty()) continue;
    if (previous != nullptr && *previous != label) ++changes;
    previous = &label;
  }
  return changes / seconds;
}

void LatencyTally::add(const recognition::StageTimes& times) {
  sum_ += times;
  ++count_;
}

std::map<std::string, double> LatencyTally::mean_ms() const {
  if (count_ == 0) return {};
  const recognition::StageTimes mean = sum_ / count_;
  return {{"features", mean.features_ms},
          {"coding", mean.coding_ms},
          {"pooling", mean.pooling_ms},
          {"classify", mean.classify_ms},
          {"total", mean.total_ms()}};
}

std::optional<Summary> summarize(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  Summary s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  const size_t n = values.size();
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.max = values.back();
  const auto rank = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(n) - 1e-9));
  s.p90 = values[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

void add_recognition_metrics(const std::vector<RequestRecord>& requests, ScenarioResult& result) {
  auto& m = result.metrics;
  AccuracyTally frames, voted;
  double request_seconds = 0;
  std::vector<std::string> frame_labels;
  for (const RequestRecord& request : requests) {
    request_seconds += request.t_end - request.t_request;
    frame_labels.clear();
    for (const FrameRecord& frame : result.frames) {
      if (frame.t < request.t_request || frame.t > request.t_end) continue;
      if (!frame.predicted.empty()) {
        frames.add(frame.truth, frame.predicted);
        frame_labels.push_back(frame.predicted);
      }
      if (!frame.voted.empty()) voted.add(frame.truth, frame.voted);
    }
    // Flicker within a request only: a new request with another object is not a flicker.
    m["label_flicker_per_s"] += flicker_per_second(frame_labels, 1.0);  // changes, scaled below
  }
  if (request_seconds > 0) m["label_flicker_per_s"] /= request_seconds;
  if (auto a = frames.accuracy()) m["frame_accuracy"] = *a;
  for (const auto& [label, a] : frames.per_class()) m["frame_accuracy." + label] = a;
  if (auto a = voted.accuracy()) m["voted_accuracy"] = *a;
  for (const auto& [label, a] : voted.per_class()) m["voted_accuracy." + label] = a;
  result.labels = voted.labels();
  result.confusion = voted.confusion(result.labels);

  if (requests.empty()) return;
  int first_right = 0, answered = 0;
  std::vector<double> times, censored;
  for (const RequestRecord& request : requests) {
    first_right += request.first_answer && *request.first_answer == request.expected;
    if (auto t = reaction_time(request)) {
      ++answered;
      times.push_back(*t);
      censored.push_back(*t);
    } else {
      censored.push_back(request.t_end - request.t_request);
    }
  }
  result.reaction_times_s = times;
  const double n = static_cast<double>(requests.size());
  m["request_accuracy"] = first_right / n;
  m["answered_fraction"] = answered / n;
  if (auto s = summarize(times)) {
    m["reaction_time_mean_s"] = s->mean;
    m["reaction_time_median_s"] = s->median;
  }
  const Summary all = *summarize(censored);  // every request, unanswered ones at full length
  m["reaction_time_p90_s"] = all.p90;
  m["reaction_time_max_s"] = all.max;
}

}  // namespace icub::scenarios
