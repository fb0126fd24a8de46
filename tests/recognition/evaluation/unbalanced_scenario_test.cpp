// The unbalanced experiment of paper §5.6 on grocery-10, set up as the paper's (three classes, 30
// training images each, one of them — tomato — with only 5, spread over its varieties); tested on
// all 40 test images of each class. The small class's test accuracy with the weighted SVM
// (eq. 17, C_p = N_neg / N_pos) must be higher than without, by a wide margin (the paper:
// 28% → 72% on Caltech-101). Pipeline: BCE, max pooling, K = 256.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "recognition/dataset.hpp"
#include "recognition/evaluation.hpp"
#include "recognition/pipeline.hpp"

namespace {

using namespace icub::recognition;

// The folder restricted to `classes` (relabelled 0..n−1), `take[c]` images of class c spread
// evenly over the class's (sorted) images: grocery-10 files are named by variety, so the first
// few would all be one variety (5 × Beef-Tomato); every ⌊n/take⌋-th image covers them all.
ImageFolder subset(const ImageFolder& folder, const std::vector<std::string>& classes,
                   const std::vector<int>& take) {
  ImageFolder out;
  out.root = folder.root;
  out.class_names = classes;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    std::vector<std::string> paths;
    for (const auto& item : folder.items)
      if (folder.class_names[item.label] == classes[c]) paths.push_back(item.path);
    std::sort(paths.begin(), paths.end());
    const std::size_t n = paths.size(), wanted = std::min<std::size_t>(n, take[c]);
    for (std::size_t i = 0; i < wanted; ++i)
      out.items.push_back({paths[i * n / wanted], static_cast<int>(c),
                           group_from_file_name(paths[i * n / wanted])});
  }
  return out;
}

double small_class_accuracy(bool weighted, const ImageFolder& train, const ImageFolder& test) {
  PipelineOptions options;
  options.dictionary.size = 256;
  options.dictionary.max_samples = 100'000;
  options.classifier.weighted = weighted;
  Pipeline pipeline(options);
  pipeline.fit(load_images(train), train.labels(), train.class_names);
  const Evaluation e =
      evaluate(test.labels(), pipeline.predict_all(load_images(test)), test.class_names);
  std::cout << (weighted ? "weighted" : "unweighted") << ": overall " << e.accuracy
            << ", per class";
  for (double a : e.per_class_accuracy) std::cout << ' ' << a;
  std::cout << '\n';
  return e.per_class_accuracy[0];
}

TEST(UnbalancedScenario, WeightedSvmLiftsTheFiveExampleClass) {
  const std::filesystem::path root =
      std::filesystem::path(ICUB_TWIN_SHARED_DIR) / "datasets" / "grocery-10";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no dataset at " << root;
  const std::vector<std::string> classes{"tomato", "banana", "juice"};
  const ImageFolder train =
      subset(scan_image_folder((root / "train").string()), classes, {5, 30, 30});
  const ImageFolder test =
      subset(scan_image_folder((root / "test").string()), classes, {40, 40, 40});
  ASSERT_EQ(train.items.size(), 65u);
  const double plain = small_class_accuracy(false, train, test);
  const double weighted = small_class_accuracy(true, train, test);
  RecordProperty("small_class_unweighted", std::to_string(plain));
  RecordProperty("small_class_weighted", std::to_string(weighted));
  // A lift of 30 points: the measured lift and the paper's are larger
  // (docs/tuning.md#test-thresholds).
  EXPECT_GT(weighted, plain + 0.3);
}

}  // namespace
