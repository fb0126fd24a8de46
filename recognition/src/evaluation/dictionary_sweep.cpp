// Dictionary-size sweep: accuracy and coding time per coder against K (see comparison.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "evaluation/comparison_stages.hpp"
#include "recognition/comparison.hpp"
#include "recognition/dictionary.hpp"

namespace icub::recognition {

SweepReport run_dictionary_sweep(const ImageFolder& train, const ImageFolder& test,
                                 const std::vector<int>& dictionary_sizes,
                                 const std::vector<CoderType>& coders,
                                 const ComparisonOptions& options, const Progress& progress) {
  options.check();
  if (dictionary_sizes.empty()) throw usage_error("no dictionary size to sweep", "dict-sizes");
  if (coders.empty()) throw usage_error("no coder to sweep", "coders");
  for (int k : dictionary_sizes)
    if (k < 1) throw usage_error("dictionary sizes must be ≥ 1", "dict-sizes");
  if (train.class_names != test.class_names)
    throw Error("train and test folders have different classes").file(test.root);
  const DenseSift sift(options.sift);
  const auto train_set =
      detail::describe_folder(train, sift, options.threads, progress, "describing train images");
  const auto test_set =
      detail::describe_folder(test, sift, options.threads, progress, "describing test images");
  const Eigen::MatrixXf sample = sample_descriptors(train_set.descriptors, options.dictionary);
  SweepReport report;
  report.n_train = static_cast<int>(train_set.descriptors.size());
  report.n_test = static_cast<int>(test_set.descriptors.size());
  PoolingOptions pooling = options.pooling;
  pooling.type = PoolingType::max;
  for (int K : dictionary_sizes) {
    DictionaryOptions dictionary_options = options.dictionary;
    dictionary_options.size = K;
    dictionary_options.max_samples = std::max(dictionary_options.max_samples, K);
    if (progress) progress("learning a dictionary of " + std::to_string(K) + " atoms", 0, 1);
    const auto dictionary =
        std::make_shared<const Dictionary>(learn_dictionary(sample, dictionary_options));
    for (CoderType type : coders) {
      CoderOptions coder_options = options.coder;
      coder_options.type = type;
      const auto coder = make_coder(coder_options, dictionary);
      const std::string what = to_string(type) + ", K = " + std::to_string(K);
      const auto train_codes = detail::encode_all(*coder, train_set.descriptors, options.threads,
                                                  progress, "coding train images (" + what + ")");
      const auto test_codes = detail::encode_all(*coder, test_set.descriptors, options.threads,
                                                 progress, "coding test images (" + what + ")");
      const auto outcome = detail::evaluate_pooling(
          pooling, options.normalization, options.classifier, train_set, train_set.groups,
          train_codes, test_set, test_codes, sample, train.class_names, options.threads, progress);
      report.points.push_back(
          SweepPoint{type, K, outcome.evaluation.accuracy, test_codes.coding_ms});
      if (progress)
        progress(what + ": accuracy " + std::to_string(outcome.evaluation.accuracy) + ", coding " +
                     std::to_string(test_codes.coding_ms) + " ms/image",
                 1, 1);
    }
  }
  return report;
}

nlohmann::json to_json(const SweepReport& report) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : report.points)
    points.push_back({{"coder", to_string(p.coder)},
                      {"dictionary_size", p.dictionary_size},
                      {"accuracy", p.accuracy},
                      {"coding_ms", p.coding_ms}});
  return {{"n_train", report.n_train}, {"n_test", report.n_test}, {"points", points}};
}

void write_sweep_plot(const SweepReport& report, const std::string& path) {
  if (report.points.empty()) throw Error("nothing to plot").file(path);
  constexpr int kPanelW = 520, kPanelH = 380, kMargin = 60;
  cv::Mat canvas(kPanelH + 40, 2 * kPanelW, CV_8UC3, cv::Scalar(255, 255, 255));
  std::map<CoderType, std::vector<SweepPoint>> by_coder;
  double k_min = 1e30, k_max = 0, t_max = 0;
  for (const auto& p : report.points) {
    by_coder[p.coder].push_back(p);
    k_min = std::min<double>(k_min, p.dictionary_size);
    k_max = std::max<double>(k_max, p.dictionary_size);
    t_max = std::max(t_max, p.coding_ms);
  }
  const double lk_min = std::log2(k_min), lk_max = std::max(std::log2(k_max), lk_min + 1);
  const cv::Scalar colours[] = {{200, 60, 40}, {40, 150, 40}, {40, 60, 200}, {160, 40, 160}};
  const auto panel = [&](int index, const std::string& title, double y_max, bool accuracy) {
    const int x0 = index * kPanelW + kMargin, x1 = (index + 1) * kPanelW - 20;
    const int y0 = kPanelH - kMargin + 20, y1 = 40;
    cv::rectangle(canvas, {x0, y1}, {x1, y0}, {0, 0, 0}, 1);
    cv::putText(canvas, title, {x0, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
    const auto to_pixel = [&](double k, double v) {
      const double fx = (std::log2(k) - lk_min) / (lk_max - lk_min);
      return cv::Point(static_cast<int>(x0 + fx * (x1 - x0)),
                       static_cast<int>(y0 - std::clamp(v / y_max, 0.0, 1.0) * (y0 - y1)));
    };
    for (const auto& [coder, points] : by_coder) {
      std::vector<SweepPoint> sorted = points;
      std::sort(sorted.begin(), sorted.end(),
                [](const auto& a, const auto& b) { return a.dictionary_size < b.dictionary_size; });
      const cv::Scalar colour = colours[static_cast<int>(coder) % 4];
      for (std::size_t i = 0; i < sorted.size(); ++i) {
        const double v = accuracy ? sorted[i].accuracy : sorted[i].coding_ms;
        const cv::Point p = to_pixel(sorted[i].dictionary_size, v);
        cv::circle(canvas, p, 4, colour, cv::FILLED, cv::LINE_AA);
        if (i > 0) {
          const double u = accuracy ? sorted[i - 1].accuracy : sorted[i - 1].coding_ms;
          cv::line(canvas, to_pixel(sorted[i - 1].dictionary_size, u), p, colour, 2, cv::LINE_AA);
        }
      }
    }
    for (const auto& p : report.points) {  // x ticks at the swept sizes
      const cv::Point at = to_pixel(p.dictionary_size, 0);
      cv::putText(canvas, std::to_string(p.dictionary_size), {at.x - 14, y0 + 18},
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
    }
    for (int t = 0; t <= 4; ++t) {  // y ticks
      const double v = y_max * t / 4;
      const int y = static_cast<int>(y0 - (y0 - y1) * t / 4.0);
      std::ostringstream label;
      label.precision(accuracy ? 2 : 3);
      label << v;
      cv::putText(canvas, label.str(), {x0 - 52, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0},
                  1, cv::LINE_AA);
    }
    cv::putText(canvas, "dictionary size K (log scale)", {x0 + 120, y0 + 40},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  };
  panel(0, "accuracy (max pooling)", 1.0, true);
  panel(1, "coding time, ms per image", std::max(t_max * 1.1, 1e-3), false);
  int legend_x = kMargin + 10;
  for (const auto& [coder, points] : by_coder) {
    const cv::Scalar colour = colours[static_cast<int>(coder) % 4];
    cv::line(canvas, {legend_x, kPanelH + 20}, {legend_x + 24, kPanelH + 20}, colour, 3);
    cv::putText(canvas, to_string(coder), {legend_x + 30, kPanelH + 25}, cv::FONT_HERSHEY_SIMPLEX,
                0.5, {0, 0, 0}, 1, cv::LINE_AA);
    legend_x += 90;
  }
  try {
    write_image_atomically(path, canvas, ImageFormat::png, {.png_compression = kPngFastest});
  } catch (const Error& e) {
    throw Error("cannot write the sweep plot: " + e.message()).file(path);
  }
}

}  // namespace icub::recognition
