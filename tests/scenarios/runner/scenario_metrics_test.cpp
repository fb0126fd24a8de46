// Scenario metrics (scenarios/scenario_metrics.hpp) on hand-made records.
#include "scenarios/scenario_metrics.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace icub::scenarios {
namespace {

TEST(AccuracyTally, CountsPerClassAndConfusion) {
  AccuracyTally tally;
  EXPECT_FALSE(tally.accuracy().has_value());
  tally.add("mug", "mug");
  tally.add("mug", "car");
  tally.add("car", "car");
  tally.add("car", "car");
  EXPECT_DOUBLE_EQ(*tally.accuracy(), 0.75);
  EXPECT_DOUBLE_EQ(tally.per_class().at("mug"), 0.5);
  EXPECT_DOUBLE_EQ(tally.per_class().at("car"), 1.0);
  const auto labels = tally.labels();
  ASSERT_EQ(labels, (std::vector<std::string>{"mug", "car"}));
  const auto confusion = tally.confusion(labels);
  EXPECT_EQ(confusion[0][0], 1);
  EXPECT_EQ(confusion[0][1], 1);
  EXPECT_EQ(confusion[1][1], 2);
  EXPECT_EQ(confusion[1][0], 0);
}

TEST(ReactionTime, CountsFromTheLaterOfRequestAndObjectInView) {
  RequestRecord request;
  request.t_request = 10;
  EXPECT_FALSE(reaction_time(request).has_value());
  request.t_first_correct = 11.2;
  EXPECT_NEAR(*reaction_time(request), 1.2, 1e-12);
  request.t_in_view = 10.5;
  EXPECT_NEAR(*reaction_time(request), 0.7, 1e-12);
}

TEST(Flicker, CountsLabelChangesIgnoringEmptyFrames) {
  EXPECT_DOUBLE_EQ(flicker_per_second({"a", "a", "", "b", "a", "a"}, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(flicker_per_second({"a", "a"}, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(flicker_per_second({"a", "b"}, 0.0), 0.0);
}

TEST(CodeStability, IdenticalCodesAreStableDisjointAreNot) {
  recognition::Codes a(4, 2), b(4, 2);
  a.insert(0, 0) = 1;
  a.insert(1, 1) = 2;
  b.insert(0, 0) = 1;
  b.insert(2, 1) = 2;
  const CodePairStability same = compare_consecutive_codes(a, a);
  EXPECT_DOUBLE_EQ(same.msd, 0);
  EXPECT_DOUBLE_EQ(same.support_overlap, 1);
  const CodePairStability half = compare_consecutive_codes(a, b);
  EXPECT_DOUBLE_EQ(half.support_overlap, 0.5);  // column 0 equal, column 1 disjoint
  EXPECT_DOUBLE_EQ(half.msd, 4);                // (0 + 8) / 2
  EXPECT_DOUBLE_EQ(half.normalized_msd, 1);     // (0 + 2) / 2
  recognition::Codes c(4, 3);
  EXPECT_THROW(compare_consecutive_codes(a, c), Error);
}

TEST(Cosine, OfRepresentations) {
  Eigen::VectorXf a(3), b(3), zero = Eigen::VectorXf::Zero(3);
  a << 1, 0, 0;
  b << 1, 1, 0;
  EXPECT_NEAR(cosine_similarity(a, b), std::sqrt(0.5), 1e-6);
  EXPECT_DOUBLE_EQ(cosine_similarity(a, zero), 0);
}

TEST(Summary, MeanMedianMax) {
  EXPECT_FALSE(summarize({}).has_value());
  const Summary s = *summarize({3, 1, 2, 10});
  EXPECT_DOUBLE_EQ(s.mean, 4);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.max, 10);
  EXPECT_DOUBLE_EQ(s.p90, 10);  // nearest rank: the 4th of 4
  std::vector<double> ten{10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_DOUBLE_EQ(summarize(ten)->p90, 9);  // the 9th of 10
  EXPECT_DOUBLE_EQ(summarize({0.5})->p90, 0.5);
}

TEST(RecognitionMetrics, FromFramesAndRequests) {
  ScenarioResult result;
  // Request 1 (t 0..1): mug shown; frames mug, car, mug, mug; voted mug on the last two.
  result.frames = {{0.25, "mug", "mug", "", std::nullopt, 0},
                   {0.5, "mug", "car", "", std::nullopt, 0},
                   {0.75, "mug", "mug", "mug", std::nullopt, 0},
                   {1.0, "mug", "mug", "mug", std::nullopt, 0},
                   // training frame between requests: no prediction, not counted
                   {1.5, "car", "", "", std::nullopt, 0},
                   // Request 2 (t 2..3): car shown, answered mug (wrong) and never right.
                   {2.5, "car", "mug", "mug", std::nullopt, 0}};
  RequestRecord r1;
  r1.t_request = 0;
  r1.t_end = 1;
  r1.expected = "mug";
  r1.first_answer = "mug";
  r1.t_first_correct = 0.75;
  RequestRecord r2;
  r2.t_request = 2;
  r2.t_end = 3;
  r2.expected = "car";
  r2.first_answer = "mug";
  add_recognition_metrics({r1, r2}, result);
  const auto& m = result.metrics;
  EXPECT_DOUBLE_EQ(m.at("frame_accuracy"), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(m.at("frame_accuracy.mug"), 0.75);
  EXPECT_DOUBLE_EQ(m.at("frame_accuracy.car"), 0.0);
  EXPECT_DOUBLE_EQ(m.at("voted_accuracy"), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.at("request_accuracy"), 0.5);
  EXPECT_DOUBLE_EQ(m.at("answered_fraction"), 0.5);
  EXPECT_DOUBLE_EQ(m.at("reaction_time_mean_s"), 0.75);
  EXPECT_DOUBLE_EQ(m.at("reaction_time_max_s"), 1.0);        // the unanswered request's length
  EXPECT_DOUBLE_EQ(m.at("reaction_time_p90_s"), 1.0);        // of {0.75, 1.0}: the 2nd
  EXPECT_DOUBLE_EQ(m.at("label_flicker_per_s"), 2.0 / 2.0);  // mug→car→mug in 2 s of requests
  ASSERT_EQ(result.reaction_times_s.size(), 1u);
  EXPECT_EQ(result.labels, (std::vector<std::string>{"mug", "car"}));
  EXPECT_EQ(result.confusion[1][0], 1);  // car answered mug
}

TEST(LatencyTally, MeansPerStage) {
  LatencyTally tally;
  tally.add({1, 2, 3, 4});
  tally.add({3, 4, 5, 6});
  const auto mean = tally.mean_ms();
  EXPECT_DOUBLE_EQ(mean.at("features"), 2);
  EXPECT_DOUBLE_EQ(mean.at("classify"), 5);
  EXPECT_DOUBLE_EQ(mean.at("total"), 14);
}

}  // namespace
}  // namespace icub::scenarios
