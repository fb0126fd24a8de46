// The paper's pooling order on twin data (§3.3–3.4, §4.2, Table 3: MLCW ≥ max pooling, LLC
// codes), in the paper's iCubWorld protocol shrunk to CI size: small hello-icubworld sets are
// generated in human mode — each of the 7 objects shown by the person in one sequence on day 1
// (training) and on another trajectory on day 2 (test) — and the same LLC pipeline is run on their
// 80×80 crops with max pooling and with MLCW pooling. As `compare`: K = 1024 (the paper's for
// iCubWorld), spatial pyramid 0,1,2, MLCW at level 4 with C = 1, concatenation, 3 folds by group
// (a class folder, one sequence, cut into blocks of consecutive frames). One set's lift is
// smaller than the spread between sets, so three generation seeds are paired and their mean lift
// is what is checked: MLCW must keep up with max pooling (at most one point below on average).
// Why this setting, what it measures and how far it is from the paper's lift:
// docs/tuning.md#pooling-order-test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include "datasets/dataset_generator.hpp"
#include "recognition/dataset.hpp"
#include "recognition/pipeline.hpp"

namespace icub::scenarios {
namespace {
namespace fs = std::filesystem;

double accuracy(recognition::PoolingType pooling, const recognition::ImageFolder& train,
                const std::vector<cv::Mat>& train_images, const recognition::ImageFolder& test,
                const std::vector<cv::Mat>& test_images) {
  recognition::PipelineOptions options;
  options.coder.type = recognition::CoderType::llc;
  options.dictionary.size = 1024;
  options.dictionary.max_samples = 100'000;
  options.pooling.type = pooling;
  options.threads = 2;
  recognition::Pipeline pipeline(options);
  pipeline.fit(train_images, train.labels(), train.class_names, {}, train.groups());
  const std::vector<recognition::Prediction> predictions = pipeline.predict_all(test_images);
  const std::vector<int> truth = test.labels();
  int right = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) right += predictions[i].label == truth[i];
  return static_cast<double>(right) / static_cast<double>(truth.size());
}

// A generated set's folder, removed however the test ends.
struct ScratchFolder {
  fs::path path;
  explicit ScratchFolder(unsigned seed)
      : path(fs::temp_directory_path() / ("icub-pooling-order-" + std::to_string(::getpid()) +
                                          "-seed" + std::to_string(seed))) {
    fs::remove_all(path);
  }
  ~ScratchFolder() { fs::remove_all(path); }
};

struct SeedResult {
  double max_accuracy = 0;
  double mlcw_accuracy = 0;
};

SeedResult measure(unsigned seed) {
  const ScratchFolder scratch(seed);
  const fs::path& root = scratch.path;
  datasets::GeneratorOptions options;
  options.preset = datasets::DatasetPreset::hello_icubworld;
  options.out = root;
  options.seed = seed;
  options.frames = 80;
  // Two worker processes, each with its own GL (docs/reliability.md#osmesa-in-two-threads).
  options.jobs = 2;
  options.worker_command = {ICUB_TWIN_CLI, "--quiet", "generator-worker"};
  options.select = [](const datasets::PlannedSequence& s) {
    return s.key.mode == sim::ExplorationMode::human;
  };
  datasets::generate_dataset(options, datasets::exploration_session_factory());

  const recognition::ImageFolder train =
      recognition::scan_image_folder((root / "crops/human/train").string());
  const recognition::ImageFolder test =
      recognition::scan_image_folder((root / "crops/human/test").string());
  EXPECT_EQ(train.class_names.size(), 7u);
  EXPECT_EQ(test.class_names, train.class_names);
  SeedResult result;
  if (::testing::Test::HasFailure()) return result;
  const std::vector<cv::Mat> train_images = recognition::load_images(train, 2);
  const std::vector<cv::Mat> test_images = recognition::load_images(test, 2);
  result.max_accuracy =
      accuracy(recognition::PoolingType::max, train, train_images, test, test_images);
  result.mlcw_accuracy =
      accuracy(recognition::PoolingType::mlcw, train, train_images, test, test_images);
  std::cout << "seed " << seed << ": train crops " << train.items.size() << ", test crops "
            << test.items.size() << ": max " << result.max_accuracy << ", mlcw "
            << result.mlcw_accuracy << "\n";
  return result;
}

TEST(PoolingOrderScenario, MlcwKeepsUpWithMaxPoolingOverThreeTwinSeeds) {
  std::vector<double> lifts;
  for (unsigned seed : {1u, 2u, 3u}) {
    const SeedResult r = measure(seed);
    // Both poolings learn the seven objects (chance 0.14).
    EXPECT_GT(r.max_accuracy, 0.3) << "seed " << seed;
    lifts.push_back(r.mlcw_accuracy - r.max_accuracy);
    RecordProperty("lift_seed_" + std::to_string(seed), std::to_string(lifts.back()));
  }
  const double mean = std::accumulate(lifts.begin(), lifts.end(), 0.0) / double(lifts.size());
  double squares = 0;
  for (double lift : lifts) squares += (lift - mean) * (lift - mean);
  const double sd = std::sqrt(squares / double(lifts.size() - 1));
  std::cout << "mean lift of MLCW over max pooling " << 100 * mean << " ± " << 100 * sd
            << " points\n";
  RecordProperty("mean_lift", std::to_string(mean));
  EXPECT_GE(mean, -0.01);
}

}  // namespace
}  // namespace icub::scenarios
