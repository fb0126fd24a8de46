// Shared stages of the comparison and the sweep (see comparison_stages.hpp).
#include "evaluation/comparison_stages.hpp"

#include <chrono>
#include <utility>

#include "common/error.hpp"
#include "common/parallel_for.hpp"
#include "recognition/dataset.hpp"
#include "recognition/mlcw_pooler.hpp"
#include "recognition/mwl_pooler.hpp"

namespace icub::recognition::detail {
namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / static_cast<double>(values.size());
}

void tick(const Progress& progress, const std::string& what, std::atomic<std::size_t>& done,
          std::size_t total) {
  const std::size_t finished = ++done;
  if (progress && (finished % 50 == 0 || finished == total)) progress(what, finished, total);
}

}  // namespace

DescribedSet describe_folder(const ImageFolder& folder, const DenseSift& sift, int threads,
                             const Progress& progress, const std::string& what) {
  const std::vector<cv::Mat> images = load_images(folder, threads);
  DescribedSet set;
  set.labels = folder.labels();
  set.groups = folder.groups();
  set.descriptors.resize(images.size());
  std::vector<double> times(images.size());
  std::atomic<std::size_t> done{0};
  parallel_for(images.size(), threads, [&](std::size_t i) {
    const auto start = Clock::now();
    set.descriptors[i] = sift.compute(images[i]);
    times[i] = elapsed_ms(start);
    tick(progress, what, done, images.size());
  });
  set.features_ms = mean(times);
  return set;
}

EncodedSet encode_all(const Coder& coder, const std::vector<Descriptors>& descriptors, int threads,
                      const Progress& progress, const std::string& what) {
  EncodedSet set;
  set.encoded.resize(descriptors.size());
  std::vector<double> times(descriptors.size());
  std::atomic<std::size_t> done{0};
  parallel_for(descriptors.size(), threads, [&](std::size_t i) {
    const Descriptors& d = descriptors[i];
    const auto start = Clock::now();
    set.encoded[i] = {coder.encode(d.values), d.keypoints, d.image_width, d.image_height};
    times[i] = elapsed_ms(start);
    tick(progress, what, done, descriptors.size());
  });
  set.coding_ms = mean(times);
  return set;
}

PoolingOutcome evaluate_pooling(const PoolingOptions& pooling,
                                const NormalizationOptions& normalization,
                                const ClassifierOptions& classifier_options,
                                const DescribedSet& train, const std::vector<int>& train_groups,
                                const EncodedSet& train_codes, const DescribedSet& test,
                                const EncodedSet& test_codes, const Eigen::MatrixXf& sample,
                                const std::vector<std::string>& class_names, int threads,
                                const Progress& progress) {
  PoolingOutcome outcome;
  const int n_classes = static_cast<int>(class_names.size());
  const int K = static_cast<int>(train_codes.encoded.front().codes.rows());
  const auto fit_start = Clock::now();
  std::unique_ptr<Pooler> pooler = make_pooler(pooling);
  if (pooler->needs_fit()) {
    if (progress) progress("fitting the " + pooler->name() + " pooler", 0, 1);
    pooler->fit({train_codes.encoded, train.labels, n_classes, sample, train_groups});
  }
  outcome.representation_dim = pooler->output_dimension(K);
  const auto represent = [&](const DescribedSet& set, const EncodedSet& codes,
                             std::vector<double>* times, const std::string& what) {
    const std::size_t n = codes.encoded.size();
    Eigen::MatrixXf X(outcome.representation_dim, static_cast<Eigen::Index>(n));
    std::atomic<std::size_t> done{0};
    parallel_for(n, threads, [&](std::size_t i) {
      const auto start = Clock::now();
      Representation z = pooler->pool(codes.encoded[i], set.descriptors[i]);
      normalize(z, normalization);
      if (times != nullptr) (*times)[i] = elapsed_ms(start);
      X.col(static_cast<Eigen::Index>(i)) = z;
      tick(progress, what, done, n);
    });
    return X;
  };
  Eigen::MatrixXf X_train = represent(train, train_codes, nullptr, "pooling train images");
  if (progress) progress("training the classifier", 0, 1);
  std::unique_ptr<Classifier> classifier = make_classifier(classifier_options);
  // MWL's training matrix alone can take gigabytes: the classifier holds the only copy.
  classifier->fit_taking(std::move(X_train), train.labels, n_classes);
  outcome.fit_ms = elapsed_ms(fit_start);

  std::vector<double> pool_times(test_codes.encoded.size());
  const Eigen::MatrixXf X_test = represent(test, test_codes, &pool_times, "pooling test images");
  outcome.pooling_ms = mean(pool_times);
  std::vector<Prediction> predictions(test_codes.encoded.size());
  std::vector<double> classify_times(predictions.size());
  parallel_for(predictions.size(), threads, [&](std::size_t i) {
    const auto start = Clock::now();
    Prediction& p = predictions[i];
    p.scores = classifier->scores(X_test.col(static_cast<Eigen::Index>(i)));
    Eigen::Index best = 0;
    p.scores.maxCoeff(&best);
    p.label = static_cast<int>(best);
    p.name = class_names[best];
    classify_times[i] = elapsed_ms(start);
  });
  outcome.classify_ms = mean(classify_times);
  outcome.evaluation = evaluate(test.labels, predictions, class_names);

  outcome.details["representation_bytes"] =
      static_cast<std::size_t>(outcome.representation_dim) * sizeof(float);
  if (const auto* mlcw = dynamic_cast<const MlcwPooler*>(pooler.get())) {
    outcome.details["spatial_weight_dS"] = mlcw->spatial_weight();
    outcome.details["combine"] = to_string(pooling.combine);
    nlohmann::json grid = nlohmann::json::array();
    for (const auto& [d, accuracy] : mlcw->mkl_validation()) grid.push_back({d, accuracy});
    if (!grid.empty()) outcome.details["mkl_validation"] = grid;
    if (n_classes > 1)
      outcome.details["mid_level_agreement"] = {
          {"train", to_json(mlcw->agreement(train_codes.encoded, train.labels))},
          {"test", to_json(mlcw->agreement(test_codes.encoded, test.labels))}};
  }
  if (const auto* mwl = dynamic_cast<const MwlPooler*>(pooler.get()))
    outcome.details["clusters"] = mwl->centres().cols();
  return outcome;
}

}  // namespace icub::recognition::detail
