// End to end on real photographs: grocery-10 (10 classes × 40 train / 40 test, ~192 px, from the
// Grocery Store Dataset; found under ICUB_TWIN_SHARED_DIR, never copied into the repository).
// Dense SIFT → BCE over a small k-means dictionary (K = 128, to keep CI fast) → max pooling over
// levels 0,1,2 → l2 → one-vs-all linear SVM. Chance is 0.10.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "recognition/dataset.hpp"
#include "recognition/evaluation.hpp"
#include "recognition/pipeline.hpp"

namespace {

using namespace icub::recognition;

const std::string dataset = std::string(ICUB_TWIN_SHARED_DIR) + "/datasets/grocery-10";

TEST(GroceryScenario, SmallDictionaryPipelineIsWellAboveChance) {
  if (!std::filesystem::is_directory(dataset)) GTEST_SKIP() << "no dataset at " << dataset;
  const ImageFolder train = scan_image_folder(dataset + "/train");
  const ImageFolder test = scan_image_folder(dataset + "/test");
  ASSERT_EQ(train.class_names.size(), 10u);
  ASSERT_EQ(test.class_names, train.class_names);

  PipelineOptions options;
  options.dictionary.size = 128;
  options.dictionary.max_samples = 50'000;
  options.coder.type = CoderType::bce;
  Pipeline pipeline(options);
  pipeline.fit(load_images(train), train.labels(), train.class_names);
  const Evaluation result =
      evaluate(test.labels(), pipeline.predict_all(load_images(test)), test.class_names);

  std::cout << "grocery-10, BCE K = 128: accuracy " << result.accuracy << ", mean AP "
            << result.mean_average_precision << '\n';
  // The threshold leaves a wide margin below the measured accuracy (docs/tuning.md#test-thresholds)
  // for other processors and library versions while staying 3.5× chance.
  EXPECT_GE(result.accuracy, 0.35) << to_json(result).dump();
  EXPECT_GE(result.mean_average_precision, 0.35);
  int classes_recognised = 0;
  for (double a : result.per_class_accuracy) classes_recognised += a > 0.1 ? 1 : 0;
  EXPECT_GE(classes_recognised, 7) << "most classes must beat chance, not just a few";
}

}  // namespace
