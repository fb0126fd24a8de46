// Method comparison and dictionary-size sweep — the shape of the paper's Tables 1–4 (coders
// with max pooling; poolings with LLC coding; BCE + MLCW; the no-pyramid ablation of §4.2) with
// measured per-stage times (Table 5 / Fig. 11), and accuracy and coding time against K (§4.3).
//
// Everything that can be shared is computed once: the dense SIFT descriptors of every train and
// test image, the dictionary (one k-means on a sample of the training descriptors), and each
// coder's encodings (every row with that coder reuses them). A row then fits its pooler (MWL's
// clusters, MLCW's mid-level classifiers), pools and normalises every image, trains the linear
// classifier on the training representations and classifies the test images. Times are per
// image, measured on the test images (features and coding shared by the rows that share them);
// `fit_ms` is the row's whole training (pooler fit + pooling of the training set + classifier).
// Images are processed data-parallel (options.threads); results do not depend on the thread
// count, times do.
//
//   ComparisonOptions options;  options.dictionary.size = 256;
//   ComparisonReport report = run_comparison(train_folder, test_folder, options, progress);
//   to_json(report, /*with_map=*/true);  to_markdown(report, true);
//   SweepReport sweep = run_dictionary_sweep(train_folder, test_folder, {256, 1024}, options);
//   write_sweep_plot(sweep, "sweep.png");
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "recognition/dataset.hpp"
#include "recognition/pipeline.hpp"

namespace icub::recognition {

// One compared method: a coder, a pooling and its pyramid levels.
struct MethodSpec {
  std::string group;  // "coding" | "pooling" | "combined" | "no pyramid" (the table section)
  CoderType coder = CoderType::llc;
  PoolingType pooling = PoolingType::max;
  std::vector<int> levels{0, 1, 2};  // spatial pyramid levels (empty for mlcw-fsr)
  // This row's own settings, for ablations: pooling fields without their "pooling." prefix
  // ("mlcw_level" = "3") and "groups" = "image" (MLCW's folds deal single images) or "layout".
  std::vector<std::pair<std::string, std::string>> settings{};
  std::string pooling_name() const;  // "mlcw", or "mlcw @mlcw_level=3@groups=image"
  // The comparison's pooling options with this row's type, levels and settings.
  PoolingOptions pooling_options(const PoolingOptions& shared) const;
  bool single_image_groups() const;  // "groups" = "image"
};

// The paper's comparison (Tables 1–4 + §4.2 ablation): vq/sc/llc/bce + max; llc + max/mwl/mlcw;
// bce + mlcw; llc + max and mwl on level 0 only, llc + mlcw-fsr.
std::vector<MethodSpec> paper_comparison_methods();

// The methods of a `--methods` text: "paper" (paper_comparison_methods), "lift" (llc and bce,
// each with max and mlcw: the rows of the MLCW lift) or a comma list of coder+pooling
// ("llc+max,llc+mlcw"), on levels 0,1,2 (mlcw-fsr: none), each with optional row settings
// "@key=value" ("llc+mlcw@mlcw_level=3@groups=image"). icub::Error (bad_usage) naming the
// unknown coder, pooling or setting.
std::vector<MethodSpec> parse_methods(const std::string& text);

struct ComparisonOptions {
  DenseSiftOptions sift;               // step 4, patch 16 (paper §4)
  DictionaryOptions dictionary;        // k-means, K = 1024 (paper §4 for iCubWorld)
  CoderOptions coder;                  // k = 5, λ = 0.1 (type is set per method)
  PoolingOptions pooling;              // mwl_clusters, mlcw_level, combine, seed (type, levels per
                                       // method)
  NormalizationOptions normalization;  // l2
  ClassifierOptions classifier;        // liblinear SVM, C = 1
  std::vector<MethodSpec> methods = paper_comparison_methods();
  int threads = 0;     // ≤ 0: one per core
  void check() const;  // throws icub::Error naming the bad field
};

struct MethodResult {
  MethodSpec method;
  // A row of another recognizer (its name, e.g. "colour-histogram-hog 1.0"): the method's
  // coder, pooling and levels do not apply.
  std::string external;
  double accuracy = 0;                // fraction in [0, 1]
  double mean_average_precision = 0;  // VOC-style mAP over the classes
  std::vector<double> per_class_accuracy;
  StageTimes times;   // per test image
  double fit_ms = 0;  // whole training of the row (see the top of the file)
  int representation_dim = 0;
  nlohmann::json details = nlohmann::json::object();  // e.g. MLCW's d_S, MWL's bytes per image
};

struct ComparisonReport {
  int dictionary_size = 0;
  int n_train = 0;
  int n_test = 0;
  std::vector<std::string> class_names;
  double dictionary_ms = 0;  // learning the dictionary, total
  std::vector<MethodResult> rows;
};

ComparisonReport run_comparison(const ImageFolder& train, const ImageFolder& test,
                                const ComparisonOptions& options, const Progress& progress = {});
// {"dictionary_size", "n_train", "n_test", "rows": [{"group", "coder", "pooling", "levels",
//  "accuracy", "timing_ms": {features, coding, pooling, classify, fit}, "representation_dim",
//  "details", ["mean_ap"]}]}
nlohmann::json to_json(const ComparisonReport& report, bool with_map);
std::string to_markdown(const ComparisonReport& report, bool with_map);

// One row over repeated comparisons (one report per seed, the same rows in the same order): the
// mean and sample standard deviation of its accuracy, and of its paired per-seed difference from
// its reference row — the same coder with max pooling on the same levels (LLC + MLCW against
// LLC + max) — so that a lift can be told apart from the seeds' noise.
struct RowSpread {
  MethodSpec method;
  std::string external;
  double mean = 0, std = 0;                   // accuracy, fraction
  std::optional<double> lift_mean, lift_std;  // against the reference row, when there is one
  std::string reference;                      // "llc + max" (empty without a reference)
};
// icub::Error when the reports do not have the same rows.
std::vector<RowSpread> accuracy_spread(const std::vector<ComparisonReport>& reports);
std::string to_markdown(const std::vector<RowSpread>& rows, int seeds);

// Fits a trainable pooler (MWL, MLCW) on training images' descriptors: encodes them with
// `coder` and hands the pooler the encodings, the labels and at most `sample_cap` of the
// descriptors (seeded sample). Does nothing for a pooler that needs no fit. Used by the benchmark.
void fit_pooler(Pooler& pooler, const Coder& coder, const std::vector<Descriptors>& train,
                const std::vector<int>& labels, int n_classes, int sample_cap = 200'000,
                std::uint64_t seed = 1);

// Accuracy and coding time per coder and dictionary size (max pooling, options.pooling.levels).
struct SweepPoint {
  CoderType coder = CoderType::llc;
  int dictionary_size = 0;
  double accuracy = 0;
  double coding_ms = 0;  // per test image
};
struct SweepReport {
  std::vector<SweepPoint> points;
  int n_train = 0;
  int n_test = 0;
};
SweepReport run_dictionary_sweep(const ImageFolder& train, const ImageFolder& test,
                                 const std::vector<int>& dictionary_sizes,
                                 const std::vector<CoderType>& coders,
                                 const ComparisonOptions& options, const Progress& progress = {});
// {"n_train", "n_test", "points": [{"coder", "dictionary_size", "accuracy", "coding_ms"}]}
nlohmann::json to_json(const SweepReport& report);
// Two panels (accuracy and coding time against log2 K), one line per coder; drawn with OpenCV.
// Throws icub::Error naming the path if it cannot be written.
void write_sweep_plot(const SweepReport& report, const std::string& path);

}  // namespace icub::recognition
