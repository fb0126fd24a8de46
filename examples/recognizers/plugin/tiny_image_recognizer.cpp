// An example recognizer plugin (scenarios/recognizer_plugin.hpp): each crop becomes a 16×16
// colour thumbnail, zero-mean and unit-length (so a camera's exposure changes do not move it), and
// the answer is the label whose mean thumbnail is closest. Built by the project as
// build/examples/libtiny_image_recognizer.so:
//   icub-twin run scenarios/on-the-fly-human.yaml --recognizer-plugin
//   build/examples/libtiny_image_recognizer.so
#include <algorithm>
#include <chrono>
#include <map>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "scenarios/recognizer_plugin.hpp"

namespace {

using icub::scenarios::LearnerAnswer;
using icub::scenarios::LearnerUpdate;

class TinyImageRecognizer : public icub::scenarios::Recognizer {
 public:
  explicit TinyImageRecognizer(const nlohmann::json& /*pipeline settings: not used*/) {}

  LearnerUpdate teach(const std::string& label, const std::vector<cv::Mat>& crops) override {
    const auto start = std::chrono::steady_clock::now();
    for (const cv::Mat& crop : crops) {
      Mean& mean = means_[label];
      const Eigen::VectorXf t = thumbnail(crop);
      mean.sum = mean.count == 0 ? t : Eigen::VectorXf(mean.sum + t);
      ++mean.count;
    }
    if (!crops.empty() && std::find(order_.begin(), order_.end(), label) == order_.end())
      order_.push_back(label);
    return record("teach", label, static_cast<int>(crops.size()), start);
  }

  LearnerUpdate forget(const std::string& label) override {
    const auto start = std::chrono::steady_clock::now();
    if (label == "all") {
      means_.clear();
      order_.clear();
    } else {
      // The twin's own icub::Error lives in the twin's binary, not in its headers: a plugin
      // throws a standard exception, which the twin reports the same way.
      if (!means_.erase(label))
        throw std::invalid_argument("cannot forget '" + label + "': never taught");
      order_.erase(std::find(order_.begin(), order_.end(), label));
    }
    return record("forget", label, 0, start);
  }

  bool prepare() override { return order_.size() >= 2; }

  std::optional<LearnerAnswer> classify(const cv::Mat& crop) override {
    if (!prepare()) return std::nullopt;
    const auto start = std::chrono::steady_clock::now();
    const Eigen::VectorXf t = thumbnail(crop);
    LearnerAnswer answer;
    answer.scores.resize(static_cast<Eigen::Index>(order_.size()));
    for (std::size_t i = 0; i < order_.size(); ++i) {
      const Mean& mean = means_.at(order_[i]);
      answer.scores[static_cast<Eigen::Index>(i)] =
          -(mean.sum / static_cast<float>(mean.count) - t).norm();
    }
    Eigen::Index best = 0;
    answer.scores.maxCoeff(&best);
    answer.index = static_cast<int>(best);
    answer.label = order_[static_cast<std::size_t>(best)];
    answer.z = t;
    answer.times.classify_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return answer;
  }

  std::optional<icub::recognition::Codes> codes(const cv::Mat&) const override {
    return std::nullopt;
  }
  std::vector<std::string> labels() const override { return order_; }
  icub::scenarios::RecognizerDescription describe() const override {
    return {"tiny-image (plugin example)", "1.0", {{"thumbnail", "16x16 BGR"}}};
  }
  const std::vector<LearnerUpdate>& updates() const override { return updates_; }

 private:
  struct Mean {
    Eigen::VectorXf sum;
    int count = 0;
  };

  static Eigen::VectorXf thumbnail(const cv::Mat& crop) {
    cv::Mat small, values;
    cv::resize(crop, small, cv::Size(16, 16), 0, 0, cv::INTER_AREA);
    small.reshape(1, 1).convertTo(values, CV_32F, 1.0 / 255.0);
    Eigen::VectorXf t = Eigen::Map<const Eigen::VectorXf>(values.ptr<float>(), values.cols);
    t.array() -= t.mean();
    const float norm = t.norm();
    if (norm > 1e-6f) t /= norm;
    return t;
  }

  LearnerUpdate record(const std::string& what, const std::string& label, int examples,
                       std::chrono::steady_clock::time_point start) {
    LearnerUpdate update{
        what, label, examples, static_cast<int>(order_.size()),
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count()};
    updates_.push_back(update);
    return update;
  }

  std::map<std::string, Mean> means_;
  std::vector<std::string> order_;  // labels() order
  std::vector<LearnerUpdate> updates_;
};

}  // namespace

ICUB_TWIN_RECOGNIZER_PLUGIN(TinyImageRecognizer)
