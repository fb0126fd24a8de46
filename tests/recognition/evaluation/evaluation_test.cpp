// Accuracy, per-class accuracy, confusion matrix, VOC average precision, the PNG picture.
#include "recognition/evaluation.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

namespace {

using namespace icub::recognition;

Prediction make_prediction(int label, std::vector<float> scores, double features_ms) {
  Prediction p;
  p.label = label;
  p.scores = Eigen::Map<Eigen::VectorXf>(scores.data(), static_cast<Eigen::Index>(scores.size()));
  p.times.features_ms = features_ms;
  return p;
}

TEST(AveragePrecision, PerfectRankingIsOne) {
  EXPECT_DOUBLE_EQ(average_precision({0.9f, 0.8f, 0.1f}, {true, true, false}), 1.0);
}

TEST(AveragePrecision, KnownInterpolatedValue) {
  // Ranking: +, −, +, −  → precision at the hits: 1, 2/3 → AP = 0.5·1 + 0.5·2/3.
  EXPECT_NEAR(average_precision({0.9f, 0.8f, 0.7f, 0.6f}, {true, false, true, false}),
              0.5 + 0.5 * 2.0 / 3.0, 1e-12);
  // −, +: the envelope at recall 1 is 1/2.
  EXPECT_NEAR(average_precision({0.9f, 0.1f}, {false, true}), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(average_precision({0.3f}, {false}), 0.0);
}

TEST(Evaluation, AccuracyConfusionAndTimes) {
  const std::vector<int> truth{0, 0, 1, 1};
  const std::vector<Prediction> predictions{
      make_prediction(0, {0.9f, 0.1f}, 2.0), make_prediction(1, {0.2f, 0.7f}, 4.0),
      make_prediction(1, {0.1f, 0.8f}, 2.0), make_prediction(1, {0.3f, 0.6f}, 4.0)};
  const Evaluation e = evaluate(truth, predictions, {"cat", "dog"});
  EXPECT_DOUBLE_EQ(e.accuracy, 0.75);
  EXPECT_DOUBLE_EQ(e.per_class_accuracy[0], 0.5);
  EXPECT_DOUBLE_EQ(e.per_class_accuracy[1], 1.0);
  EXPECT_EQ(e.confusion, (std::vector<std::vector<int>>{{1, 1}, {0, 2}}));
  EXPECT_DOUBLE_EQ(e.mean_times.features_ms, 3.0);
  // cat scores 0.9 (cat), 0.3 (dog), 0.2 (cat), 0.1 (dog): AP = ½·1 + ½·⅔.
  EXPECT_NEAR(e.average_precision[0], 0.5 + 0.5 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.average_precision[1], 0.5 + 0.5 * 2.0 / 3.0, 1e-12);  // 0.8 d, 0.7 c, 0.6 d
  const auto json = to_json(e);
  EXPECT_DOUBLE_EQ(json["per_class"]["dog"].get<double>(), 1.0);
  EXPECT_EQ(json["confusion"]["matrix"][0][1], 1);

  const std::string path = ::testing::TempDir() + "confusion_test.png";
  write_confusion_png(e, path);
  const cv::Mat picture = cv::imread(path);
  ASSERT_FALSE(picture.empty());
  EXPECT_GT(picture.cols, 2 * 48);
  std::remove(path.c_str());
}

}  // namespace
