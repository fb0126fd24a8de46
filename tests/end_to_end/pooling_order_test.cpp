// The paper's pooling order on twin data (§3.3–3.4, §4.2, Table 3: MLCW ≥ max pooling, LLC
// codes): human-mode sessions of four objects give training crops and, from other trajectories,
// test crops; the same LLC pipeline is run with max pooling and with MLCW pooling, and MLCW must
// name at least as many test crops right as max pooling.
//
// The setting follows the paper's iCubWorld experiment, shrunk to CI size:
//  - every object is shown in 3 training sessions of 4 s (12 s of demonstration, near the real
//    app's ~10 s per object; every 2nd crop kept) and tested on 2 other sessions of 3 s: one
//    session per object covers a single trajectory, too few views for the supervised mid-level
//    classifiers (docs/tuning.md#pooling-order-test).
//  - K = 1024, the paper's K for iCubWorld (§4). The mid-level classifiers are linear in the
//    K-dimensional cell descriptors; at small K they are weak, and MLCW's margin over max comes
//    with K.
//  - mid-level cells at level 2 (4×4 cells of 20×20 px on the 80×80 crops, ~20 descriptors
//    each): the paper's level 4 on an 80×80 crop leaves 1–2 descriptors per 5×5 px cell, nothing
//    to pool.
// Spatial pyramid 0,1,2, MLCW combine "concat", final linear SVM C = 1, as the paper (§4).
// The accuracies this setting gives are in docs/tuning.md#pooling-order-test.
#include <gtest/gtest.h>

#include "recognition/pipeline.hpp"
#include "sim/exploration/exploration_session.hpp"

namespace icub::scenarios {
namespace {

struct Crops {
  std::vector<cv::Mat> images;
  std::vector<int> labels;
};

// Every `stride`-th crop of one human-mode session of `object`.
void collect(const std::string& object, int label, std::uint64_t seed, double seconds, int stride,
             Crops& crops) {
  sim::HumanSessionOptions options;
  options.common.object = object;
  options.common.seed = seed;
  options.common.day.seed = 11;
  options.common.duration_s = seconds;
  auto session = sim::make_human_session(options);
  int kept = 0;
  while (!session->done()) {
    const sim::Frame frame = session->next_frame();
    if (frame.crop.empty()) continue;
    if (kept++ % stride != 0) continue;
    crops.images.push_back(frame.crop);
    crops.labels.push_back(label);
  }
}

double accuracy(recognition::PoolingType pooling, const Crops& train, const Crops& test,
                const std::vector<std::string>& names) {
  recognition::PipelineOptions options;
  options.coder.type = recognition::CoderType::llc;
  options.dictionary.size = 1024;
  options.dictionary.max_samples = 30'000;
  options.dictionary.max_iterations = 30;
  options.pooling.type = pooling;
  options.pooling.mlcw_level = 2;  // 4×4 mid-level cells on 80×80 crops
  options.threads = 2;
  recognition::Pipeline pipeline(options);
  pipeline.fit(train.images, train.labels, names);
  const std::vector<recognition::Prediction> predictions = pipeline.predict_all(test.images);
  int right = 0;
  for (std::size_t i = 0; i < test.images.size(); ++i) {
    right += predictions[i].label == test.labels[i];
  }
  return static_cast<double>(right) / static_cast<double>(test.images.size());
}

TEST(PoolingOrderScenario, MlcwAtLeastMaxPoolingOnTwinCrops) {
  const std::vector<std::string> objects{"mug_2", "car_1", "ball_3", "bottle_1"};
  Crops train, test;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const int label = static_cast<int>(i);
    for (std::uint64_t j = 0; j < 3; ++j)
      collect(objects[i], label, 1000 + 10 * i + j, 4.0, 2, train);
    for (std::uint64_t j = 0; j < 2; ++j)
      collect(objects[i], label, 2000 + 10 * i + j, 3.0, 1, test);
  }
  ASSERT_GE(train.images.size(), 300u);
  ASSERT_GE(test.images.size(), 300u);
  const double max_accuracy = accuracy(recognition::PoolingType::max, train, test, objects);
  const double mlcw_accuracy = accuracy(recognition::PoolingType::mlcw, train, test, objects);
  RecordProperty("max_accuracy", std::to_string(max_accuracy));
  RecordProperty("mlcw_accuracy", std::to_string(mlcw_accuracy));
  std::cout << "train crops " << train.images.size() << ", test crops " << test.images.size()
            << ": max " << max_accuracy << ", mlcw " << mlcw_accuracy << "\n";
  EXPECT_GT(max_accuracy, 0.5);  // both learn the four objects (chance 0.25)
  EXPECT_GE(mlcw_accuracy, max_accuracy);
}

}  // namespace
}  // namespace icub::scenarios
