// The unbalanced experiment of paper §5.6 on grocery-10: three classes, two trained with all 40
// images and one (tomato) with only its first 5; tested on all 40 test images of each. The small
// class's test accuracy with the weighted SVM (eq. 17, C_p = N_neg / N_pos) must be higher than
// without (the paper: 28% → 72% on Caltech-101). Pipeline: BCE, max pooling, K = 256.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "recognition/dataset.hpp"
#include "recognition/evaluation.hpp"
#include "recognition/pipeline.hpp"

namespace {

using namespace icub::recognition;

// The folder restricted to `classes` (relabelled 0..n−1), at most `cap[c]` images per class.
ImageFolder subset(const ImageFolder& folder, const std::vector<std::string>& classes,
                   const std::vector<int>& cap) {
  ImageFolder out;
  out.root = folder.root;
  out.class_names = classes;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    int taken = 0;
    for (const auto& item : folder.items)
      if (folder.class_names[item.label] == classes[c] && taken < cap[c]) {
        out.items.push_back({item.path, static_cast<int>(c)});
        ++taken;
      }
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
      subset(scan_image_folder((root / "train").string()), classes, {5, 40, 40});
  const ImageFolder test =
      subset(scan_image_folder((root / "test").string()), classes, {40, 40, 40});
  ASSERT_EQ(train.items.size(), 85u);
  const double plain = small_class_accuracy(false, train, test);
  const double weighted = small_class_accuracy(true, train, test);
  RecordProperty("small_class_unweighted", std::to_string(plain));
  RecordProperty("small_class_weighted", std::to_string(weighted));
  EXPECT_GT(weighted, plain + 0.05);
}

}  // namespace
