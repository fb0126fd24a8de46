// The paper's pooling order on twin data (§3.3–3.4, §4.2, Table 3: MLCW ≥ max pooling, LLC
// codes), in the paper's iCubWorld protocol shrunk to CI size: a small hello-icubworld set is
// generated in human mode — each of the 7 objects shown by the person in one sequence on day 1
// (training) and on another trajectory on day 2 (test) — and the same LLC pipeline is run on its
// 80×80 crops with max pooling and with MLCW pooling; MLCW must name at least as many test crops
// right as max pooling. As `compare`: K = 1024 (the paper's for iCubWorld), spatial pyramid
// 0,1,2, MLCW at level 4 with C = 1, concatenation, 3 folds by group (a class folder, one
// sequence, cut into blocks of consecutive frames). Why this setting and what it gives:
// docs/tuning.md#pooling-order-test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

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

// The generated set's folder, removed however the test ends.
struct ScratchFolder {
  fs::path path = fs::temp_directory_path() / ("icub-pooling-order-" + std::to_string(::getpid()));
  ScratchFolder() { fs::remove_all(path); }
  ~ScratchFolder() { fs::remove_all(path); }
};

TEST(PoolingOrderScenario, MlcwAtLeastMaxPoolingOnTwinCrops) {
  const ScratchFolder scratch;
  const fs::path& root = scratch.path;
  datasets::GeneratorOptions options;
  options.preset = datasets::DatasetPreset::hello_icubworld;
  options.out = root;
  options.seed = 1;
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
  ASSERT_EQ(train.class_names.size(), 7u);
  ASSERT_EQ(test.class_names, train.class_names);
  const std::vector<cv::Mat> train_images = recognition::load_images(train, 2);
  const std::vector<cv::Mat> test_images = recognition::load_images(test, 2);
  const double max_accuracy =
      accuracy(recognition::PoolingType::max, train, train_images, test, test_images);
  const double mlcw_accuracy =
      accuracy(recognition::PoolingType::mlcw, train, train_images, test, test_images);
  RecordProperty("max_accuracy", std::to_string(max_accuracy));
  RecordProperty("mlcw_accuracy", std::to_string(mlcw_accuracy));
  std::cout << "train crops " << train.items.size() << ", test crops " << test.items.size()
            << ": max " << max_accuracy << ", mlcw " << mlcw_accuracy << "\n";
  EXPECT_GT(max_accuracy, 0.3);  // both learn the seven objects (chance 0.14)
  EXPECT_GE(mlcw_accuracy, max_accuracy);
}

}  // namespace
}  // namespace icub::scenarios
