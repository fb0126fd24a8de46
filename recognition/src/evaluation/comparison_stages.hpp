// The shared stages of the method comparison and the dictionary sweep (comparison.hpp), internal:
// describe every image once, sample descriptors for the dictionary, encode once per coder, and
// evaluate one pooling on given encodings.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "recognition/coder.hpp"
#include "recognition/dataset.hpp"
#include "recognition/dense_sift.hpp"
#include "recognition/evaluation.hpp"
#include "recognition/normalization.hpp"
#include "recognition/pipeline.hpp"
#include "recognition/pooling.hpp"

namespace icub::recognition::detail {

struct DescribedSet {
  std::vector<Descriptors> descriptors;
  std::vector<int> labels;
  std::vector<int> groups;  // ImageFolder::groups (MLCW's cross-fitting)
  double features_ms = 0;   // mean per image
};

// Loads and describes every image of the folder (data-parallel); the images are not kept.
DescribedSet describe_folder(const ImageFolder& folder, const DenseSift& sift, int threads,
                             const Progress& progress, const std::string& what);

struct EncodedSet {
  std::vector<EncodedImage> encoded;
  double coding_ms = 0;  // mean per image
};
EncodedSet encode_all(const Coder& coder, const std::vector<Descriptors>& descriptors, int threads,
                      const Progress& progress, const std::string& what);

struct PoolingOutcome {
  Evaluation evaluation;
  double pooling_ms = 0;   // mean per test image (pool + normalise)
  double classify_ms = 0;  // mean per test image
  double fit_ms = 0;       // pooler fit + training representations + classifier, total
  int representation_dim = 0;
  nlohmann::json details = nlohmann::json::object();
};

// Fits `pooling` on the training encodings (MLCW's folds by `train_groups`), trains the
// classifier, classifies the test set.
PoolingOutcome evaluate_pooling(const PoolingOptions& pooling,
                                const NormalizationOptions& normalization,
                                const ClassifierOptions& classifier, const DescribedSet& train,
                                const std::vector<int>& train_groups, const EncodedSet& train_codes,
                                const DescribedSet& test, const EncodedSet& test_codes,
                                const Eigen::MatrixXf& sample,
                                const std::vector<std::string>& class_names, int threads,
                                const Progress& progress);

}  // namespace icub::recognition::detail
