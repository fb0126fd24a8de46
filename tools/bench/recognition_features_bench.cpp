// Speed of the front of the recognition pipeline on one 160×160 image (issue 3 "Performance"):
// dense SIFT (step 4, patch 16 → 1369 descriptors, flat and Gaussian window) and each coder at
// K = 1024 (k = 5), plus approximate BCE at K = 1024 and 4096 (c = 500). The image is a
// deterministic texture; the dictionary is sampled at random from its own descriptors. One thread.
//   build/tools/bench/recognition_features_bench --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "recognition/coder.hpp"
#include "recognition/dense_sift.hpp"

namespace {

using namespace icub::recognition;

// Smooth blobs plus fine noise: realistic gradient statistics, no flat areas.
cv::Mat textured_image() {
  cv::Mat image(160, 160, CV_8UC3);
  std::mt19937 generator(42);
  std::uniform_int_distribution<int> noise(-20, 20);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) {
      const double v =
          128 + 60 * std::sin(x * 0.21) * std::cos(y * 0.13) + 30 * std::sin((x + 2 * y) * 0.07);
      const int g = std::clamp(static_cast<int>(v) + noise(generator), 0, 255);
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(g, (g + 40) % 256, 255 - g);
    }
  return image;
}

const Descriptors& descriptors() {
  static const Descriptors d = DenseSift(DenseSiftOptions{}).compute(textured_image());
  return d;
}

// K atoms: the image's descriptors (and noisy copies of them when K exceeds their number).
std::shared_ptr<const Dictionary> dictionary(int size) {
  std::mt19937 generator(size);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  std::uniform_int_distribution<int> pick(0, descriptors().count() - 1);
  auto d = std::make_shared<Dictionary>();
  d->atoms.resize(128, size);
  for (int k = 0; k < size; ++k) {
    d->atoms.col(k) = descriptors().values.col(pick(generator));
    for (int r = 0; r < 128; ++r)
      d->atoms(r, k) = std::max(0.0f, d->atoms(r, k) + noise(generator));
    d->atoms.col(k).normalize();
  }
  return d;
}

void BM_DenseSift(benchmark::State& state) {
  DenseSiftOptions options;
  options.gaussian_window = state.range(0) != 0;
  const DenseSift sift(options);
  const cv::Mat image = textured_image();
  for (auto _ : state) benchmark::DoNotOptimize(sift.compute(image));
  state.SetLabel(options.gaussian_window ? "gaussian window" : "flat window");
  state.counters["descriptors"] = descriptors().count();
}
BENCHMARK(BM_DenseSift)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Coder(benchmark::State& state, CoderOptions options) {
  const int size = static_cast<int>(state.range(0));
  const auto coder = make_coder(options, dictionary(size));
  const Eigen::MatrixXf& x = descriptors().values;
  for (auto _ : state) benchmark::DoNotOptimize(coder->encode(x));
  state.SetLabel(coder->name() + " K=" + std::to_string(size));
}
BENCHMARK_CAPTURE(BM_Coder, vq, CoderOptions{.type = CoderType::vq})
    ->Arg(1024)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Coder, sc, CoderOptions{.type = CoderType::sc})
    ->Arg(1024)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Coder, llc, CoderOptions{.type = CoderType::llc})
    ->Arg(1024)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Coder, bce, CoderOptions{.type = CoderType::bce})
    ->Arg(1024)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Coder, bce_ann, CoderOptions{.type = CoderType::bce, .bce_approximate = true})
    ->Arg(1024)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
