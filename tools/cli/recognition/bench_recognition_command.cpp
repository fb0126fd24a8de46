// `icub-twin bench recognition`: per-stage time per 160×160 image of the recognition pipeline
// (dense SIFT step 4 / patch 16, K = 1024, k = 5, max pooling over levels 0,1,2, one-vs-all SVM
// over 10 classes) for each coder, plus BCE approximate (kd-forest, c = 500) at K = 1024 and 4096
// — the paper's Fig. 11 / Table 5 on the machine it runs on (docs/benchmarks.md). Single thread;
// medians over repetitions. The images are synthetic and deterministic (seeded oriented gratings,
// blobs and noise, one texture family per class) so the benchmark needs no dataset; the
// dictionaries are k-means on their descriptors (few iterations: the timing, not the accuracy, is
// measured). Each stage is timed in wall clock (the JSON's *_ms) and in thread CPU time (*_cpu_ms,
// the better measure on a loaded machine); classify_ms is the linear classifier alone.
#include <spdlog/spdlog.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "recognition/classifier.hpp"
#include "recognition/coder.hpp"
#include "recognition/comparison.hpp"
#include "recognition/dense_sift.hpp"
#include "recognition/dictionary.hpp"
#include "recognition/normalization.hpp"
#include "recognition/pooling.hpp"

namespace icub::cli {
namespace {

using namespace icub::recognition;
using Clock = std::chrono::steady_clock;

constexpr int kSide = 160;
constexpr int kClasses = 10;

struct BenchArguments {
  std::string json;
  int repetitions = 5;
  int train_per_class = 3;
};

// Class c: a grating at angle c·18° and a class-specific period, seeded blobs, Gaussian noise.
cv::Mat synthetic_image(int c, unsigned seed) {
  std::mt19937 random(seed * 7919u + static_cast<unsigned>(c));
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  const float angle = static_cast<float>(c) * 0.314159f, period = 6.0f + 1.5f * (c % 5);
  const float phase = 6.2831f * uniform(random);
  cv::Mat image(kSide, kSide, CV_32F);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x)
      image.at<float>(y, x) =
          0.5f +
          0.3f * std::sin((x * std::cos(angle) + y * std::sin(angle)) * 6.2831f / period + phase);
  for (int b = 0; b < 6; ++b) {
    const cv::Point centre(static_cast<int>(uniform(random) * kSide),
                           static_cast<int>(uniform(random) * kSide));
    const cv::Size axes(5 + static_cast<int>(uniform(random) * 20),
                        5 + static_cast<int>(uniform(random) * 20));
    cv::ellipse(image, centre, axes, 30.0 * c, 0, 360, cv::Scalar(uniform(random)), cv::FILLED);
  }
  cv::Mat noise(kSide, kSide, CV_32F);
  cv::randn(noise, 0.0, 0.05);  // cv's RNG state is seeded below, per image
  image += noise;
  cv::Mat out;
  image.convertTo(out, CV_8U, 255.0);
  cv::cvtColor(out, out, cv::COLOR_GRAY2BGR);
  return out;
}

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the calling thread in ms: on a shared, loaded machine it is what one core spent,
// while wall-clock time also counts the waits for a core.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// Wall-clock and thread-CPU time of one stage, appended to two series.
class StageTimer {
 public:
  StageTimer(std::vector<double>& wall, std::vector<double>& cpu) : wall_(wall), cpu_(cpu) {}
  ~StageTimer() {
    cpu_.push_back(thread_cpu_ms() - cpu_start_);
    wall_.push_back(ms_since(wall_start_));
  }

 private:
  std::vector<double>& wall_;
  std::vector<double>& cpu_;
  Clock::time_point wall_start_ = Clock::now();
  double cpu_start_ = thread_cpu_ms();
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct Times {
  double features_ms, coding_ms, pooling_ms, classify_ms, predict_ms;
};
struct Row {
  std::string name;
  Times wall, cpu;
};

Row bench_row(const std::string& name, const CoderOptions& coder_options,
              std::shared_ptr<const Dictionary> dictionary, const DenseSift& sift,
              const std::vector<Descriptors>& train, const std::vector<int>& labels,
              const std::vector<cv::Mat>& test, int repetitions,
              PoolingType pooling_type = PoolingType::max) {
  const auto coder = make_coder(coder_options, dictionary);
  PoolingOptions pooling_options;
  pooling_options.type = pooling_type;  // mwl / mlcw: fitted on the training images
  const auto pooler = make_pooler(pooling_options);
  fit_pooler(*pooler, *coder, train, labels, kClasses);
  const NormalizationOptions normalization;
  const auto represent = [&](const Descriptors& d) {
    Representation z =
        pooler->pool({coder->encode(d.values), d.keypoints, d.image_width, d.image_height}, d);
    normalize(z, normalization);
    return z;
  };
  Eigen::MatrixXf X(pooler->output_dimension(dictionary->size()),
                    static_cast<Eigen::Index>(train.size()));
  for (std::size_t i = 0; i < train.size(); ++i)
    X.col(static_cast<Eigen::Index>(i)) = represent(train[i]);
  LinearSvmClassifier classifier(ClassifierOptions{});
  classifier.fit(X, labels, kClasses);

  enum Stage { features, coding, pooling, classify, predict, stages };
  std::vector<double> wall[stages], cpu[stages];
  int checksum = 0;  // keeps the predictions observable
  for (int r = 0; r < repetitions; ++r)
    for (const auto& image : test) {
      std::optional<StageTimer> timer(std::in_place, wall[features], cpu[features]);
      const Descriptors d = sift.compute(image);
      timer.emplace(wall[coding], cpu[coding]);
      const EncodedImage encoded{coder->encode(d.values), d.keypoints, d.image_width,
                                 d.image_height};
      timer.emplace(wall[pooling], cpu[pooling]);
      Representation z = pooler->pool(encoded, d);
      normalize(z, normalization);
      timer.emplace(wall[classify], cpu[classify]);
      checksum += classifier.predict(z);
      timer.emplace(wall[predict], cpu[predict]);
      checksum += classifier.predict(represent(sift.compute(image)));
      timer.reset();
    }
  spdlog::debug("{}: prediction checksum {}", name, checksum);
  const auto medians = [&](std::vector<double>* series) {
    return Times{median(series[features]), median(series[coding]), median(series[pooling]),
                 median(series[classify]), median(series[predict])};
  };
  return {name, medians(wall), medians(cpu)};
}

void run_bench(const BenchArguments& a) {
  if (a.repetitions < 1) throw usage_error("must be at least 1", "--repetitions");
  if (a.train_per_class < 1) throw usage_error("must be at least 1", "--train-per-class");
  cv::setNumThreads(1);
  const DenseSift sift(DenseSiftOptions{});  // step 4, patch 16
  std::vector<Descriptors> train;
  std::vector<int> labels;
  std::vector<cv::Mat> test;
  for (int c = 0; c < kClasses; ++c) {
    for (int i = 0; i < a.train_per_class; ++i) {
      cv::theRNG().state = 1000u + static_cast<unsigned>(c * 100 + i);
      train.push_back(sift.compute(synthetic_image(c, 1 + i)));
      labels.push_back(c);
    }
    cv::theRNG().state = 5000u + static_cast<unsigned>(c);
    test.push_back(synthetic_image(c, 1000));
  }
  const Eigen::MatrixXf sample =
      sample_descriptors(train, DictionaryOptions{}, /*spread_over_images=*/false);
  const auto dictionary_of = [&](int size) {
    spdlog::info("learning a K = {} dictionary on {} synthetic descriptors", size, sample.cols());
    DictionaryOptions options;
    options.size = size;
    options.max_iterations = 8;
    return std::make_shared<const Dictionary>(learn_dictionary(sample, options));
  };
  const auto d1024 = dictionary_of(1024);
  const auto d4096 = dictionary_of(4096);

  std::vector<Row> rows;
  for (const auto type : {CoderType::vq, CoderType::sc, CoderType::llc, CoderType::bce}) {
    spdlog::info("timing {}", to_string(type));
    CoderOptions options;
    options.type = type;
    rows.push_back(
        bench_row(to_string(type), options, d1024, sift, train, labels, test, a.repetitions));
  }
  for (const auto& [name, dictionary] : {std::pair{std::string("bce-ann-1024"), d1024},
                                         std::pair{std::string("bce-ann-4096"), d4096}}) {
    spdlog::info("timing {}", name);
    CoderOptions options;
    options.type = CoderType::bce_ann;
    rows.push_back(bench_row(name, options, dictionary, sift, train, labels, test, a.repetitions));
  }
  for (const PoolingType pooling : {PoolingType::mwl, PoolingType::mlcw}) {  // LLC coding
    spdlog::info("timing llc + {}", to_string(pooling));
    rows.push_back(bench_row(to_string(pooling), CoderOptions{.type = CoderType::llc}, d1024, sift,
                             train, labels, test, a.repetitions, pooling));
  }

  nlohmann::json report{{"image", std::to_string(kSide) + "x" + std::to_string(kSide)},
                        {"rows", nlohmann::json::object()}};
  for (const bool cpu : {false, true}) {
    std::cout << "ms per 160x160 image, " << (cpu ? "thread CPU time" : "wall clock")
              << " (median of " << a.repetitions * kClasses << ", one thread)\n"
              << std::left << std::setw(14) << "coder" << std::right << std::setw(10) << "features"
              << std::setw(10) << "coding" << std::setw(10) << "pooling" << std::setw(10)
              << "classify" << std::setw(10) << "predict" << '\n'
              << std::fixed << std::setprecision(2);
    for (const auto& row : rows) {
      const Times& t = cpu ? row.cpu : row.wall;
      std::cout << std::left << std::setw(14) << row.name << std::right << std::setw(10)
                << t.features_ms << std::setw(10) << t.coding_ms << std::setw(10) << t.pooling_ms
                << std::setw(10) << t.classify_ms << std::setw(10) << t.predict_ms << '\n';
    }
  }
  for (const auto& row : rows)
    report["rows"][row.name] = {
        {"features_ms", row.wall.features_ms},    {"coding_ms", row.wall.coding_ms},
        {"pooling_ms", row.wall.pooling_ms},      {"classify_ms", row.wall.classify_ms},
        {"predict_ms", row.wall.predict_ms},      {"features_cpu_ms", row.cpu.features_ms},
        {"coding_cpu_ms", row.cpu.coding_ms},     {"pooling_cpu_ms", row.cpu.pooling_ms},
        {"classify_cpu_ms", row.cpu.classify_ms}, {"predict_cpu_ms", row.cpu.predict_ms}};
  if (!a.json.empty()) icub::write_file_atomically(a.json, report.dump(2) + "\n");
}

void register_bench_recognition(CLI::App& app) {
  auto* command = bench_command(app).add_subcommand(
      "recognition",
      "Per-stage time per 160x160 image of the recognition pipeline for each coder (VQ, SC, LLC,\n"
      "BCE exact, BCE approximate at K = 1024 and 4096), one thread, synthetic images.");
  auto a = std::make_shared<BenchArguments>();
  command->add_option("--json", a->json, "Write the table as JSON to this file")
      ->check(output_file());
  command->add_option("--repetitions", a->repetitions, "Passes over the 10 test images")
      ->capture_default_str();
  command
      ->add_option("--train-per-class", a->train_per_class,
                   "Synthetic training images per class (dictionary and SVMs)")
      ->capture_default_str();
  command->callback([a] { run_bench(*a); });
}

const CommandRegistration registration{"bench recognition", register_bench_recognition};

}  // namespace
}  // namespace icub::cli
