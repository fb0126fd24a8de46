// Speed of the pooling stage of prediction (docs/benchmarks.md#mlcw-vs-mwl): max pooling vs MWL (P
// = 16) vs MLCW (level 4, N = 10 classes) on one 160×160 image's LLC codes at K = 1024 (k = 5), the
// part of `predict` where the three differ: pool + normalise + the linear classifier's scores
// (D × 10 weights, D = the representation size). Dense SIFT and coding are shared and benchmarked
// in recognition_features_bench. The poolers are fitted on 30 synthetic textured images (3 per
// class); the dictionary is sampled from their descriptors. One thread.
//   build/tools/bench/supervised_pooling_bench --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "recognition/classifier.hpp"
#include "recognition/coder.hpp"
#include "recognition/dense_sift.hpp"
#include "recognition/dictionary.hpp"
#include "recognition/mlcw_pooler.hpp"
#include "recognition/mwl_pooler.hpp"
#include "recognition/normalization.hpp"

namespace {

using namespace icub::recognition;

constexpr int kClasses = 10;
constexpr int kAtoms = 1024;

// Class-dependent waves plus per-image noise and phase.
cv::Mat textured_image(int label, int index) {
  cv::Mat image(160, 160, CV_8UC3);
  std::mt19937 generator(label * 101 + index);
  std::uniform_int_distribution<int> noise(-20, 20);
  const double fx = 0.08 + 0.03 * label, fy = 0.2 - 0.012 * label, phase = index * 0.7;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) {
      const double v = 128 + 60 * std::sin(x * fx + phase) * std::cos(y * fy) +
                       30 * std::sin((x + 2 * y) * 0.07 * (1 + label % 3));
      const int g = std::clamp(static_cast<int>(v) + noise(generator), 0, 255);
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(g, (g + 40) % 256, 255 - g);
    }
  return image;
}

struct Fixture {
  std::unique_ptr<Pooler> fitted(PoolingType type) const {
    PoolingOptions options;
    options.type = type;
    auto pooler = make_pooler(options);
    if (pooler->needs_fit()) pooler->fit({encoded, labels, kClasses, sample});
    return pooler;
  }

  std::vector<Descriptors> descriptors;
  std::vector<EncodedImage> encoded;
  std::vector<int> labels;
  Eigen::MatrixXf sample;
  std::unique_ptr<Coder> coder;
  std::unique_ptr<Pooler> max, mwl, mlcw;
  Descriptors test_descriptors;
  EncodedImage test_encoded;

  Fixture() {
    const DenseSift sift(DenseSiftOptions{});
    for (int c = 0; c < kClasses; ++c)
      for (int i = 0; i < 3; ++i) {
        descriptors.push_back(sift.compute(textured_image(c, i)));
        labels.push_back(c);
      }
    DictionaryOptions random_dictionary;
    random_dictionary.method = DictionaryOptions::Method::random;
    random_dictionary.size = kAtoms;
    sample = sample_descriptors(descriptors, random_dictionary, /*spread_over_images=*/false);
    const auto dictionary =
        std::make_shared<const Dictionary>(learn_dictionary(sample, random_dictionary));
    coder = make_coder(CoderOptions{.type = CoderType::llc}, dictionary);
    for (const auto& d : descriptors)
      encoded.push_back({coder->encode(d.values), d.keypoints, d.image_width, d.image_height});
    max = fitted(PoolingType::max);
    mwl = fitted(PoolingType::mwl);
    mlcw = fitted(PoolingType::mlcw);
    test_descriptors = sift.compute(textured_image(4, 17));
    test_encoded = {coder->encode(test_descriptors.values), test_descriptors.keypoints,
                    test_descriptors.image_width, test_descriptors.image_height};
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_PoolAndClassify(benchmark::State& state, int which) {
  const Fixture& f = fixture();
  const Pooler& pooler = which == 0 ? *f.max : which == 1 ? *f.mwl : *f.mlcw;
  const int dimension = pooler.output_dimension(kAtoms);
  LinearModel model{Eigen::MatrixXf::Random(dimension, kClasses), Eigen::VectorXf::Zero(kClasses)};
  for (auto _ : state) {
    Representation z = pooler.pool(f.test_encoded, f.test_descriptors);
    normalize(z, NormalizationOptions{});
    benchmark::DoNotOptimize(model.scores(z));
  }
  state.SetLabel(pooler.name() + " D=" + std::to_string(dimension));
  state.counters["dimension"] = dimension;
  state.counters["bytes_per_image"] = static_cast<double>(dimension) * sizeof(float);
}
BENCHMARK_CAPTURE(BM_PoolAndClassify, max, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PoolAndClassify, mwl, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PoolAndClassify, mlcw, 2)->Unit(benchmark::kMillisecond);

void BM_Coding(benchmark::State& state) {  // the shared stage, for the whole-predict total
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.coder->encode(f.test_descriptors.values));
  state.SetLabel("llc K=1024");
}
BENCHMARK(BM_Coding)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
