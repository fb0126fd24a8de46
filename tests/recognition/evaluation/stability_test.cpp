// Code stability (paper Fig. 5): identical grids are perfectly stable; on real photographs BCE
// and LLC keep their code supports under a 2-pixel grid shift much better than SC.
#include "recognition/stability.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <random>

#include "common/error.hpp"
#include "recognition/image.hpp"

namespace icub::recognition {
namespace {

cv::Mat textured(int width, int height, unsigned seed) {
  cv::Mat image(height, width, CV_8UC1);
  std::mt19937 generator(seed);
  std::uniform_int_distribution<int> value(0, 255);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.at<unsigned char>(y, x) = value(generator);
  return image;
}

std::vector<std::unique_ptr<Coder>> all_coders(std::shared_ptr<const Dictionary> dictionary) {
  std::vector<std::unique_ptr<Coder>> coders;
  for (const auto type : {CoderType::vq, CoderType::sc, CoderType::llc, CoderType::bce})
    coders.push_back(make_coder(CoderOptions{.type = type}, dictionary));
  return coders;
}

std::vector<const Coder*> pointers(const std::vector<std::unique_ptr<Coder>>& coders) {
  std::vector<const Coder*> result;
  for (const auto& coder : coders) result.push_back(coder.get());
  return result;
}

std::shared_ptr<const Dictionary> dictionary_of(const std::vector<cv::Mat>& images, int size) {
  const DenseSift sift(DenseSiftOptions{});
  std::vector<Descriptors> all;
  Eigen::Index total = 0;
  for (const auto& image : images) {
    all.push_back(sift.compute(image));
    total += all.back().count();
  }
  Eigen::MatrixXf descriptors(128, total);
  Eigen::Index at = 0;
  for (const auto& d : all) {
    descriptors.middleCols(at, d.count()) = d.values;
    at += d.count();
  }
  DictionaryOptions options;
  options.size = size;
  options.max_iterations = 20;
  return std::make_shared<Dictionary>(learn_dictionary(descriptors, options));
}

TEST(Stability, CompareCodesKnownValues) {
  Codes a(4, 1), b(4, 1);
  a.insert(0, 0) = 1.0f;
  a.insert(2, 0) = 2.0f;
  b.insert(2, 0) = 1.5f;
  b.insert(3, 0) = -1.0f;
  const CodeStability s = compare_codes(a, 0, b, 0);
  EXPECT_DOUBLE_EQ(s.msd, 1.0 + 0.25 + 1.0);
  EXPECT_DOUBLE_EQ(s.support_overlap, 1.0 / 3.0);
  const Codes empty(4, 1);
  EXPECT_DOUBLE_EQ(compare_codes(empty, 0, empty, 0).support_overlap, 1.0);
}

TEST(Stability, ZeroShiftIsPerfectlyStable) {
  const std::vector<cv::Mat> images{textured(48, 48, 1), textured(40, 56, 2)};
  const auto coders = all_coders(dictionary_of(images, 32));
  StabilityOptions options;
  options.shift = 0;
  const StabilityResult result = measure_stability(images, pointers(coders), options);
  EXPECT_EQ(result.images, 2);
  EXPECT_EQ(result.pairs, 9 * 9 + 7 * 11);
  ASSERT_EQ(result.per_coder.size(), 4u);
  for (const auto& [name, s] : result.per_coder) {
    EXPECT_EQ(s.msd, 0.0) << name;
    EXPECT_EQ(s.support_overlap, 1.0) << name;
  }
}

TEST(Stability, ShiftedGridPairsByGridCoordinate) {
  const DenseSift sift(DenseSiftOptions{});
  const cv::Mat image = textured(40, 32, 3);
  const auto pairs = pair_by_grid(sift.compute(image), sift.compute_shifted(image, 2, 0));
  EXPECT_EQ(pairs.size(), 6u * 5u);  // the shifted grid has one column less: (40−16−2)/4+1 = 6
  for (const auto& [a, b] : pairs) EXPECT_EQ(a % 7, b % 6);
}

TEST(Stability, ErrorsNameTheProblem) {
  const auto coders = all_coders(dictionary_of({textured(32, 32, 4)}, 8));
  EXPECT_THROW(measure_stability({}, pointers(coders), StabilityOptions{}), Error);
  EXPECT_THROW(measure_stability({textured(32, 32, 4)}, {}, StabilityOptions{}), Error);
  StabilityOptions options;
  options.shift = -1;
  EXPECT_THROW(options.check(), Error);
  EXPECT_THROW(measure_stability({textured(17, 32, 4)}, pointers(coders), StabilityOptions{}),
               Error);
}

TEST(Stability, BceIsMoreStableThanScOnRealPhotographs) {
  const std::filesystem::path root =
      std::filesystem::path(ICUB_TWIN_SHARED_DIR) / "datasets/grocery-10/train";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "grocery-10 not found at " << root;
  std::vector<cv::Mat> images;
  for (const char* name : {"apple", "banana", "juice", "milk", "pepper", "tomato"}) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(root / name))
      files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    cv::Mat image;
    cv::resize(read_image(files.front().string()), image, cv::Size(160, 160));
    images.push_back(image);
  }
  const auto coders = all_coders(dictionary_of(images, 256));
  const StabilityResult result = measure_stability(images, pointers(coders), StabilityOptions{});
  const auto& sc = result.per_coder.at("sc");
  const auto& bce = result.per_coder.at("bce");
  const auto& llc = result.per_coder.at("llc");
  for (const auto& [name, s] : result.per_coder)
    std::cout << name << ": msd " << s.msd << ", normalized msd " << s.normalized_msd
              << ", support overlap " << s.support_overlap << '\n';
  // What holds on our data (see the report in stability.hpp): the paper's support-overlap
  // ordering — BCE and LLC keep their non-zero atoms under the shift far better than SC.
  // The squared differences do not follow the paper here: BCE's values are dot products ≈ 1, so
  // its raw msd is the largest, and even scale-free (unit-norm codes) SC is on par with BCE.
  EXPECT_GT(bce.support_overlap, sc.support_overlap + 0.1);
  EXPECT_GT(llc.support_overlap, sc.support_overlap + 0.1);
  EXPECT_GT(bce.msd, sc.msd);
  for (const auto& [name, s] : result.per_coder) {
    EXPECT_GT(s.msd, 0.0) << name;  // a 2-pixel shift does change the codes
    EXPECT_LT(s.support_overlap, 1.0) << name;
  }
}

}  // namespace
}  // namespace icub::recognition
