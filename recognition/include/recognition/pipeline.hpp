// Pipeline — the whole coding-pooling recogniser of the paper (§3.1, Fig. 3): image → dense SIFT
// → code over a dictionary → spatial-pyramid pooling → normalisation → one-vs-all linear
// classifier → label + per-class scores.
//
// `fit` learns the dictionary on a sample of the training descriptors (at most
// dictionary.max_samples, spread evenly over the images, zero descriptors excluded), fits a
// trainable pooler if the pooling needs it (cross-fitted by group), represents every training image
// and trains the classifier. The classifier keeps the training representations, so `add_examples`,
// `add_class` and `forget_class` retrain without recomputing any old representation (the
// dictionary and the pooler stay as fitted). Images are processed data-parallel on
// `options.threads` threads; results do not depend on the thread count (each image's result has
// its own slot, every random choice is seeded). After `fit`, `represent`/`predict` are const and
// thread-safe. `save` writes a versioned archive (recognition/archive.hpp, kind "pipeline",
// version kPipelineFormatVersion) holding the options, the class names, the dictionary, the
// pooler's and the classifier's state; `load` refuses another version or a corrupt file.
//
//   Pipeline pipeline(PipelineOptions{});                  // paper defaults
//   pipeline.fit(images, labels, {"apple", "banana"});
//   Prediction p = pipeline.predict(image);                // p.label, p.name, p.scores, p.times
//   pipeline.save("model.icubrec");  Pipeline again = Pipeline::load("model.icubrec");
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "recognition/classifier.hpp"
#include "recognition/coder.hpp"
#include "recognition/dense_sift.hpp"
#include "recognition/dictionary.hpp"
#include "recognition/normalization.hpp"
#include "recognition/pooling.hpp"

namespace icub::recognition {

constexpr int kPipelineFormatVersion = 1;

struct PipelineOptions {
  DenseSiftOptions sift;               // step 4, patch 16 (paper §4)
  DictionaryOptions dictionary;        // k-means, K = 1024, 1 M samples (paper §4)
  CoderOptions coder;                  // BCE, k = 5 (paper §3.2, §4)
  PoolingOptions pooling;              // max over levels 0, 1, 2 (paper §4)
  NormalizationOptions normalization;  // l2 (α = 1: no power normalisation)
  ClassifierOptions classifier;        // liblinear SVM, C = 1
  bool augment_flip = false;           // also train on horizontally flipped copies (paper §5.5)
  int threads = 0;                     // worker threads over images; ≤ 0: one per core
  // Throws icub::Error (bad_usage) naming the bad field by its dotted name, e.g.
  // "coder.neighbours".
  void check() const;
  // Every stage's fields ("sift.step", ..., "classifier.lambda"), then "augment_flip" and
  // "threads": the names of the JSON keys, the scenario files' keys and the CLI's flags.
  static const OptionTable<PipelineOptions>& table();
};

// The dotted names nested: {"sift": {"step": 4, ...}, ..., "threads": 0}.
nlohmann::json to_json(const PipelineOptions& options);
// Throws icub::Error (field = the dotted name) on a missing or ill-typed key. Also reads the
// files written before approximate BCE was a coder type ("coder.bce_approximate": true).
PipelineOptions pipeline_options_from_json(const nlohmann::json& json);

// Wall time per stage, milliseconds.
struct StageTimes {
  double features_ms = 0;
  double coding_ms = 0;
  double pooling_ms = 0;  // pooling + normalisation
  double classify_ms = 0;
  StageTimes& operator+=(const StageTimes& other);
  StageTimes operator/(double n) const;
  double total_ms() const { return features_ms + coding_ms + pooling_ms + classify_ms; }
};

struct Prediction {
  int label = -1;
  std::string name;
  Eigen::VectorXf scores;  // one per class, in class_names order
  StageTimes times;
};

// Progress of long work: (what, done, total), e.g. ("encoding train images", 120, 400).
using Progress = std::function<void(const std::string&, std::size_t, std::size_t)>;

class Pipeline {
 public:
  explicit Pipeline(PipelineOptions options);

  // `groups`: related images share an id (a sequence, an instance; ImageFolder::groups), and a
  // trainable pooler's cross-fitting keeps each group in one fold (grouped_folds in pooling.hpp);
  // empty: every image its own group. A flipped copy (augment_flip) is in its image's group.
  void fit(const std::vector<cv::Mat>& images, const std::vector<int>& labels,
           std::vector<std::string> class_names, const Progress& progress = {},
           const std::vector<int>& groups = {});
  Representation represent(const cv::Mat& image, StageTimes* times = nullptr) const;
  // The image's descriptors coded over the dictionary (what the pooler sees); needs fit or load.
  EncodedImage encode(const cv::Mat& image) const;
  Prediction predict(const cv::Mat& image) const;
  std::vector<Prediction> predict_all(const std::vector<cv::Mat>& images,
                                      const Progress& progress = {}) const;

  // Learning on the fly; old representations are kept, not recomputed.
  void add_examples(const std::vector<cv::Mat>& images, const std::vector<int>& labels);
  int add_class(const std::string& name, const std::vector<cv::Mat>& images);  // → its label
  void forget_class(const std::string& name);

  void save(const std::string& path) const;
  static Pipeline load(const std::string& path);

  bool trained() const { return classifier_ != nullptr; }
  const PipelineOptions& options() const { return options_; }
  const std::vector<std::string>& class_names() const { return class_names_; }
  const Dictionary& dictionary() const;
  const Classifier& classifier() const;
  int representation_dimension() const;
  const Pooler& pooler() const { return *pooler_; }  // e.g. MLCW's learned d_S
  // Mean time per training image of each stage during the last fit.
  const StageTimes& training_times() const { return training_times_; }

 private:
  void require_trained() const;
  std::vector<cv::Mat> with_flips(const std::vector<cv::Mat>& images) const;
  Eigen::MatrixXf represent_all(const std::vector<cv::Mat>& images, const std::string& what,
                                const Progress& progress, StageTimes* mean_times) const;

  PipelineOptions options_;
  std::vector<std::string> class_names_;
  std::shared_ptr<const Dictionary> dictionary_;
  std::unique_ptr<DenseSift> sift_;
  std::unique_ptr<Coder> coder_;
  std::unique_ptr<Pooler> pooler_;
  std::unique_ptr<Classifier> classifier_;
  StageTimes training_times_;
};

}  // namespace icub::recognition
