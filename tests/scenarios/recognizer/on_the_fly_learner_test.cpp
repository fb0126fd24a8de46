// The built-in learner's first fit: with MLCW, the crops of one showing (one `teach`) are one
// group of the cross-fitting, so a showing never trains the weights of its own crops.
#include "scenarios/on_the_fly_learner.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>

#include "recognition/mlcw_pooler.hpp"

namespace {

using namespace icub;

// 48 × 48 grey stripes, horizontal or vertical, with a random period and noise.
std::vector<cv::Mat> stripes(bool vertical, int count, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> period(5, 9);
  std::normal_distribution<float> noise(0.0f, 10.0f);
  std::vector<cv::Mat> crops;
  for (int n = 0; n < count; ++n) {
    cv::Mat image(48, 48, CV_8UC3);
    const int p = period(random);
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        const int t = vertical ? x : y;
        const auto v =
            cv::saturate_cast<std::uint8_t>(((t / p) % 2 ? 190.0f : 60.0f) + noise(random));
        image.at<cv::Vec3b>(y, x) = cv::Vec3b(v, v, v);
      }
    crops.push_back(image);
  }
  return crops;
}

recognition::PipelineOptions mlcw_options(int folds) {
  recognition::PipelineOptions options;
  options.dictionary.size = 16;
  options.dictionary.max_samples = 5000;
  options.sift.step = 8;
  options.pooling.type = recognition::PoolingType::mlcw;
  options.pooling.mlcw_level = 2;
  options.pooling.mlcw_folds = folds;
  options.threads = 2;
  return options;
}

const std::vector<int>& training_folds(const scenarios::OnTheFlyLearner& learner) {
  return dynamic_cast<const recognition::MlcwPooler&>(learner.pipeline()->pooler())
      .training_folds();
}

TEST(OnTheFlyLearner, EachShowingIsOneGroupOfTheCrossFitting) {
  scenarios::OnTheFlyLearner learner(mlcw_options(2));
  learner.teach("flat", stripes(false, 4, 1));
  learner.teach("tall", stripes(true, 4, 2));
  learner.teach("flat", stripes(false, 4, 3));
  learner.teach("tall", stripes(true, 4, 4));
  ASSERT_TRUE(learner.classify(stripes(true, 1, 9).front()).has_value());
  // Training order: flat's two showings, then tall's; two showings per class over two folds.
  const std::vector<int>& fold = training_folds(learner);
  ASSERT_EQ(fold.size(), 16u);
  for (int showing = 0; showing < 4; ++showing)
    for (int k = 1; k < 4; ++k) EXPECT_EQ(fold[4 * showing + k], fold[4 * showing]) << showing;
  EXPECT_NE(fold[0], fold[4]);
  EXPECT_NE(fold[8], fold[12]);
}

TEST(OnTheFlyLearner, ASingleShowingIsCutIntoBlocksOfConsecutiveCrops) {
  scenarios::OnTheFlyLearner learner(mlcw_options(3));
  learner.teach("flat", stripes(false, 6, 5));
  learner.teach("tall", stripes(true, 6, 6));
  ASSERT_TRUE(learner.prepare());
  const std::vector<int>& fold = training_folds(learner);
  ASSERT_EQ(fold.size(), 12u);
  for (int block = 0; block < 6; ++block) EXPECT_EQ(fold[2 * block], fold[2 * block + 1]) << block;
  EXPECT_NE(fold[0], fold[2]);
  EXPECT_NE(fold[2], fold[4]);
}

}  // namespace
