#include "recognition/evaluation.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace icub::recognition {

double average_precision(const std::vector<float>& scores, const std::vector<bool>& relevant) {
  const std::size_t n = scores.size();
  const auto positives = std::count(relevant.begin(), relevant.end(), true);
  if (positives == 0) return 0.0;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  std::vector<double> precision(n), recall(n);
  double hits = 0;
  for (std::size_t r = 0; r < n; ++r) {
    hits += relevant[order[r]] ? 1 : 0;
    precision[r] = hits / static_cast<double>(r + 1);
    recall[r] = hits / static_cast<double>(positives);
  }
  for (std::size_t r = n - 1; r-- > 0;) precision[r] = std::max(precision[r], precision[r + 1]);
  double ap = 0, previous_recall = 0;
  for (std::size_t r = 0; r < n; ++r) {
    ap += (recall[r] - previous_recall) * precision[r];
    previous_recall = recall[r];
  }
  return ap;
}

Evaluation evaluate(const std::vector<int>& truth, const std::vector<Prediction>& predictions,
                    const std::vector<std::string>& class_names) {
  if (truth.size() != predictions.size())
    throw Error("one prediction per test image is needed").field("predictions");
  const int n_classes = static_cast<int>(class_names.size());
  Evaluation e;
  e.class_names = class_names;
  e.n_test = static_cast<int>(truth.size());
  e.confusion.assign(n_classes, std::vector<int>(n_classes, 0));
  int correct = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const int t = truth[i], p = predictions[i].label;
    if (t < 0 || t >= n_classes || p < 0 || p >= n_classes)
      throw Error("label outside the class list").field("predictions");
    ++e.confusion[t][p];
    correct += t == p ? 1 : 0;
    e.mean_times += predictions[i].times;
  }
  e.accuracy = truth.empty() ? 0.0 : static_cast<double>(correct) / truth.size();
  if (!truth.empty()) e.mean_times = e.mean_times / static_cast<double>(truth.size());
  for (int c = 0; c < n_classes; ++c) {
    const int total = std::accumulate(e.confusion[c].begin(), e.confusion[c].end(), 0);
    e.per_class_accuracy.push_back(total == 0 ? 0.0
                                              : static_cast<double>(e.confusion[c][c]) / total);
    std::vector<float> scores;
    std::vector<bool> relevant;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (predictions[i].scores.size() != n_classes)
        throw Error("prediction scores do not match the class list").field("predictions");
      scores.push_back(predictions[i].scores[c]);
      relevant.push_back(truth[i] == c);
    }
    e.average_precision.push_back(average_precision(scores, relevant));
  }
  e.mean_average_precision = n_classes == 0 ? 0.0
                                            : std::accumulate(e.average_precision.begin(),
                                                              e.average_precision.end(), 0.0) /
                                                  n_classes;
  return e;
}

nlohmann::json to_json(const Evaluation& e) {
  nlohmann::json per_class = nlohmann::json::object(), ap = nlohmann::json::object();
  for (std::size_t c = 0; c < e.class_names.size(); ++c) {
    per_class[e.class_names[c]] = e.per_class_accuracy[c];
    ap[e.class_names[c]] = e.average_precision[c];
  }
  return {{"accuracy", e.accuracy},
          {"per_class", per_class},
          {"average_precision", ap},
          {"mean_average_precision", e.mean_average_precision},
          {"confusion", {{"classes", e.class_names}, {"matrix", e.confusion}}},
          {"timing_ms",
           {{"features", e.mean_times.features_ms},
            {"coding", e.mean_times.coding_ms},
            {"pooling", e.mean_times.pooling_ms},
            {"classify", e.mean_times.classify_ms}}},
          {"n_test", e.n_test}};
}

void write_confusion_png(const Evaluation& e, const std::string& path) {
  const int n = static_cast<int>(e.class_names.size());
  if (n == 0) throw Error("no classes to draw").file(path);
  constexpr int kCell = 48, kMargin = 8;
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  int label_width = 0;
  for (const auto& name : e.class_names)
    label_width = std::max(label_width, cv::getTextSize(name, font, 0.45, 1, nullptr).width);
  const int left = label_width + 2 * kMargin, top = label_width + 2 * kMargin + 20;
  char title[96];
  std::snprintf(title, sizeof(title), "true (rows) vs predicted (columns), accuracy %.1f%%",
                100.0 * e.accuracy);
  const int title_width = cv::getTextSize(title, font, 0.45, 1, nullptr).width + 2 * kMargin;
  cv::Mat image(top + n * kCell + kMargin, std::max(left + n * kCell + kMargin, title_width),
                CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(image, title, {kMargin, 16}, font, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (int r = 0; r < n; ++r) {
    const int total = std::max(1, std::accumulate(e.confusion[r].begin(), e.confusion[r].end(), 0));
    for (int c = 0; c < n; ++c) {
      const double fraction = static_cast<double>(e.confusion[r][c]) / total;
      const int shade = static_cast<int>(255 * (1 - fraction));
      const cv::Rect cell(left + c * kCell, top + r * kCell, kCell, kCell);
      // Diagonal in blue shades, errors in red shades (BGR).
      const cv::Scalar colour =
          r == c ? cv::Scalar(255, shade, shade) : cv::Scalar(shade, shade, 255);
      cv::rectangle(image, cell, colour, cv::FILLED);
      cv::rectangle(image, cell, cv::Scalar(160, 160, 160), 1);
      const std::string count = std::to_string(e.confusion[r][c]);
      const cv::Size size = cv::getTextSize(count, font, 0.45, 1, nullptr);
      cv::putText(image, count,
                  {cell.x + (kCell - size.width) / 2, cell.y + (kCell + size.height) / 2}, font,
                  0.45, fraction > 0.6 ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), 1,
                  cv::LINE_AA);
    }
    cv::putText(image, e.class_names[r], {kMargin, top + r * kCell + kCell / 2 + 5}, font, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  // Column names, written vertically: draw horizontally on a strip, rotate it.
  for (int c = 0; c < n; ++c) {
    cv::Mat strip(kCell, label_width + kMargin, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(strip, e.class_names[c], {0, kCell / 2 + 5}, font, 0.45, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    rotated.copyTo(
        image(cv::Rect(left + c * kCell, top - rotated.rows - 4, rotated.cols, rotated.rows)));
  }
  try {
    write_image_atomically(path, image, ImageFormat::png, {.png_compression = kPngFastest});
  } catch (const Error& e) {
    throw Error("cannot write the confusion-matrix picture: " + e.message()).file(path);
  }
}

}  // namespace icub::recognition
