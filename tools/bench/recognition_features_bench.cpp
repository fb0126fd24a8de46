// Speed of the front of the recognition pipeline on one 160×160 image (docs/benchmarks.md):
// dense SIFT (step 4, patch 16 → 1369 descriptors, flat and Gaussian window) and each coder at
// K = 1024 (k = 5), plus approximate BCE at K = 1024 and 4096 (c = 500). The image is a
// deterministic texture; the dictionary is sampled at random from its own descriptors. One thread.
// BM_GroceryCoder codes real photographs instead (LLC and exact BCE): 40 grocery-10 test images
// at 160×160 against a k-means K = 1024 dictionary of 40 training images (10 iterations: the
// timing is measured, not the accuracy); set ICUB_TWIN_GROCERY to the dataset's root to run it.
//   build/tools/bench/recognition_features_bench --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
//   ICUB_TWIN_GROCERY=/path/to/grocery-10 build/tools/bench/recognition_features_bench
//     --benchmark_filter=Grocery
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>

#include "recognition/coder.hpp"
#include "recognition/dataset.hpp"
#include "recognition/dense_sift.hpp"
#include "recognition/dictionary.hpp"
#include "recognition/image.hpp"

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
BENCHMARK_CAPTURE(BM_Coder, bce_ann, CoderOptions{.type = CoderType::bce_ann})
    ->Arg(1024)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);

struct GroceryData {
  std::vector<Eigen::MatrixXf> images;  // descriptors of each test image
  std::shared_ptr<const Dictionary> dictionary;
};

// Every 10th image of a split, resized to 160×160.
std::vector<cv::Mat> grocery_images(const std::string& split) {
  const ImageFolder folder = scan_image_folder(split);
  std::vector<cv::Mat> out;
  for (std::size_t i = 0; i < folder.items.size(); i += 10) {
    cv::Mat image;
    cv::resize(read_image(folder.items[i].path), image, cv::Size(160, 160), 0, 0, cv::INTER_AREA);
    out.push_back(image);
  }
  return out;
}

const GroceryData* grocery() {
  static const std::optional<GroceryData> data = []() -> std::optional<GroceryData> {
    const char* root = std::getenv("ICUB_TWIN_GROCERY");
    if (!root) return std::nullopt;
    const DenseSift sift(DenseSiftOptions{});
    DictionaryOptions options;
    options.max_iterations = 10;
    GroceryData data;
    data.dictionary = std::make_shared<const Dictionary>(
        learn_dictionary(grocery_images(std::string(root) + "/train"), sift, options,
                         {.spread_over_images = false}));
    for (const cv::Mat& image : grocery_images(std::string(root) + "/test"))
      data.images.push_back(sift.compute(image).values);
    return data;
  }();
  return data ? &*data : nullptr;
}

void BM_GroceryCoder(benchmark::State& state, CoderOptions options) {
  const GroceryData* data = grocery();
  if (!data) {
    state.SkipWithError("set ICUB_TWIN_GROCERY to the grocery-10 root");
    return;
  }
  const auto coder = make_coder(options, data->dictionary);
  std::size_t image = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(coder->encode(data->images[image++ % data->images.size()]));
  state.SetLabel(coder->name() + " K=1024, grocery-10");
}
BENCHMARK_CAPTURE(BM_GroceryCoder, llc, CoderOptions{.type = CoderType::llc})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GroceryCoder, bce, CoderOptions{.type = CoderType::bce})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
