// DenseSift: grid geometry, known descriptors of synthetic edges, low-contrast and size handling.
#include "recognition/dense_sift.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>

#include "common/error.hpp"

namespace icub::recognition {
namespace {

cv::Mat textured(int width, int height, unsigned seed = 7) {
  cv::Mat image(height, width, CV_8UC3);
  std::mt19937 generator(seed);
  std::uniform_int_distribution<int> value(0, 255);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(value(generator), value(generator), value(generator));
  return image;
}

// Energy of each of the 8 orientation bins, summed over the 4×4 spatial bins (VLFeat layout:
// orientation fastest).
std::array<double, 8> orientation_energy(const Eigen::VectorXf& descriptor) {
  std::array<double, 8> energy{};
  for (int i = 0; i < descriptor.size(); ++i) energy[i % 8] += descriptor[i];
  return energy;
}

TEST(DenseSift, GridCountAndKeypointCentres) {
  DenseSift sift(DenseSiftOptions{});
  const Descriptors d = sift.compute(textured(160, 160));
  ASSERT_EQ(d.count(), 37 * 37);
  EXPECT_EQ(d.dimension(), 128);
  EXPECT_EQ(d.image_width, 160);
  // First patch covers pixels [0, 16): centre 8 in VLFeat's pixel-centre coordinates, 8.5 here.
  EXPECT_FLOAT_EQ(d.keypoints.front().x, 8.5f);
  EXPECT_FLOAT_EQ(d.keypoints.front().y, 8.5f);
  EXPECT_FLOAT_EQ(d.keypoints.back().x, 8.5f + 36 * 4);
  EXPECT_FLOAT_EQ(d.keypoints.back().y, 8.5f + 36 * 4);
  EXPECT_EQ(d.keypoints[38].grid_x, 1);
  EXPECT_EQ(d.keypoints[38].grid_y, 1);
  EXPECT_FLOAT_EQ(d.keypoints[38].x, 12.5f);
  EXPECT_FLOAT_EQ(d.keypoints[0].patch_size, 16.0f);
}

TEST(DenseSift, NonSquareImageCount) {
  DenseSift sift(DenseSiftOptions{});
  const Descriptors d = sift.compute(textured(50, 30));
  EXPECT_EQ(d.count(), ((50 - 16) / 4 + 1) * ((30 - 16) / 4 + 1));
  EXPECT_EQ(d.keypoints.back().grid_x, (50 - 16) / 4);
  EXPECT_EQ(d.keypoints.back().grid_y, (30 - 16) / 4);
}

TEST(DenseSift, OddBinSizeCountAndCentre) {
  DenseSiftOptions options;
  options.patch_sizes = {12};  // bin size 3
  options.step = 3;
  const Descriptors d = DenseSift(options).compute(textured(41, 20));
  EXPECT_EQ(d.count(), ((41 - 12) / 3 + 1) * ((20 - 12) / 3 + 1));
  EXPECT_FLOAT_EQ(d.keypoints.front().x, 6.0f);  // patch [0, 12)
  EXPECT_FLOAT_EQ(d.keypoints[1].x, 9.0f);
}

TEST(DenseSift, MultiScaleCountsEveryScale) {
  DenseSiftOptions options;
  options.patch_sizes = {8, 16, 24, 32};
  DenseSift sift(options);
  const Descriptors d = sift.compute(textured(64, 48));
  int expected = 0;
  for (int p : options.patch_sizes) expected += ((64 - p) / 4 + 1) * ((48 - p) / 4 + 1);
  ASSERT_EQ(d.count(), expected);
  EXPECT_EQ(d.keypoints.back().scale_index, 3);
  EXPECT_FLOAT_EQ(d.keypoints.back().patch_size, 32.0f);
  EXPECT_FLOAT_EQ(d.keypoints.front().x, 4.5f);  // first 8-pixel patch: pixels [0, 8)
}

TEST(DenseSift, DescriptorsAreUnitNormOrZero) {
  DenseSift sift(DenseSiftOptions{});
  const Descriptors d = sift.compute(textured(64, 64));
  for (int c = 0; c < d.count(); ++c) EXPECT_NEAR(d.values.col(c).norm(), 1.0f, 1e-3f);
}

TEST(DenseSift, VerticalEdgeEnergyInHorizontalGradientBin) {
  // Dark left half, bright right half: the gradient points along +x (orientation bin 0).
  cv::Mat image(64, 64, CV_8UC1, cv::Scalar(20));
  image.colRange(32, 64).setTo(220);
  DenseSift sift(DenseSiftOptions{});
  const Descriptors d = sift.compute(image);
  int checked = 0;
  for (int c = 0; c < d.count(); ++c) {
    if (std::abs(d.keypoints[c].x - 32.0f) > 2.0f) continue;  // patches straddling the edge
    const auto energy = orientation_energy(d.values.col(c));
    double total = 0;
    for (double e : energy) total += e;
    EXPECT_GT(energy[0] / total, 0.9) << "keypoint x " << d.keypoints[c].x;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(DenseSift, HorizontalEdgeEnergyInVerticalGradientBin) {
  // Dark top, bright bottom: gradient along +y (image y points down), orientation bin 2 (90°).
  cv::Mat image(64, 64, CV_8UC1, cv::Scalar(20));
  image.rowRange(32, 64).setTo(220);
  DenseSift sift(DenseSiftOptions{});
  const Descriptors d = sift.compute(image);
  int checked = 0;
  for (int c = 0; c < d.count(); ++c) {
    if (std::abs(d.keypoints[c].y - 32.0f) > 2.0f) continue;
    const auto energy = orientation_energy(d.values.col(c));
    double total = 0;
    for (double e : energy) total += e;
    EXPECT_GT(energy[2] / total, 0.9);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(DenseSift, FlatImageGivesZeroDescriptorsButKeepsTheGrid) {
  cv::Mat image(40, 40, CV_8UC3, cv::Scalar(90, 90, 90));
  DenseSift sift(DenseSiftOptions{});
  const Descriptors d = sift.compute(image);
  ASSERT_EQ(d.count(), 7 * 7);
  EXPECT_EQ(d.values.squaredNorm(), 0.0f);
}

TEST(DenseSift, GaussianWindowDiffersFromFlatWindow) {
  DenseSiftOptions gaussian;
  gaussian.gaussian_window = true;
  const cv::Mat image = textured(48, 48);
  const Descriptors flat = DenseSift(DenseSiftOptions{}).compute(image);
  const Descriptors weighted = DenseSift(gaussian).compute(image);
  ASSERT_EQ(flat.count(), weighted.count());
  EXPECT_GT((flat.values - weighted.values).norm(), 0.1f);
  EXPECT_NEAR(weighted.values.col(0).norm(), 1.0f, 1e-3f);
}

TEST(DenseSift, ColourAndGreyInputsAgree) {
  const cv::Mat colour = textured(32, 32);
  cv::Mat grey;
  cv::Mat channels[3];
  cv::split(colour, channels);
  cv::Mat same(32, 32, CV_8UC3);
  cv::merge(std::vector<cv::Mat>{channels[0], channels[0], channels[0]}, same);
  const Descriptors a = DenseSift(DenseSiftOptions{}).compute(same);
  const Descriptors b = DenseSift(DenseSiftOptions{}).compute(channels[0]);
  EXPECT_LT((a.values - b.values).norm(), 1e-4f);
}

TEST(DenseSift, ShiftedGridMovesTheCentres) {
  DenseSift sift(DenseSiftOptions{});
  const Descriptors d = sift.compute_shifted(textured(160, 160), 2, 0);
  ASSERT_EQ(d.count(), ((160 - 16 - 2) / 4 + 1) * 37);
  EXPECT_FLOAT_EQ(d.keypoints.front().x, 10.5f);
  EXPECT_FLOAT_EQ(d.keypoints.front().y, 8.5f);
  EXPECT_EQ(d.keypoints.front().grid_x, 0);
  // Shifting the grid by a whole step reproduces the unshifted grid's next column.
  const cv::Mat image = textured(64, 64);
  const Descriptors base = sift.compute(image);
  const Descriptors step = sift.compute_shifted(image, 4, 0);
  EXPECT_LT((base.values.col(1) - step.values.col(0)).norm(), 1e-5f);
}

TEST(DenseSift, TooSmallImageIsAnError) {
  DenseSift sift(DenseSiftOptions{});
  EXPECT_THROW(sift.compute(textured(15, 40)), Error);
  EXPECT_THROW(sift.compute_shifted(textured(17, 40), 2, 0), Error);
  EXPECT_NO_THROW(sift.compute(textured(16, 16)));
  EXPECT_EQ(sift.compute(textured(16, 16)).count(), 1);
}

TEST(DenseSift, OptionsCheckNamesTheField) {
  DenseSiftOptions options;
  options.step = 0;
  try {
    options.check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "sift.step");
  }
  options = {};
  options.patch_sizes = {10};
  EXPECT_THROW(DenseSift{options}, Error);
}

}  // namespace
}  // namespace icub::recognition
