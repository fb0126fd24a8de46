// The parts every Classifier shares: options check, linear scores, training-set checks,
// serialisation and the factory.
#include "recognition/classifier.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "common/json_integer.hpp"

namespace icub::recognition {

Eigen::VectorXf LinearModel::scores(const Representation& z) const {
  if (z.size() != weights.rows())
    throw Error("representation has " + std::to_string(z.size()) + " entries, the model expects " +
                std::to_string(weights.rows()))
        .field("z");
  return weights.transpose() * z + bias;
}

int Classifier::predict(const Representation& z) const {
  const Eigen::VectorXf s = scores(z);
  Eigen::Index best = 0;
  s.maxCoeff(&best);
  return static_cast<int>(best);
}

void Classifier::check_training_set(const Eigen::MatrixXf& X, const std::vector<int>& labels,
                                    int n_classes) {
  if (static_cast<std::size_t>(X.cols()) != labels.size())
    throw Error("one label per example is needed").field("labels");
  if (n_classes < 1) throw Error("at least one class is needed").field("n_classes");
  std::vector<int> count(n_classes, 0);
  for (int label : labels) {
    if (label < 0 || label >= n_classes)
      throw Error("label " + std::to_string(label) + " outside [0, " + std::to_string(n_classes) +
                  ")")
          .field("labels");
    ++count[label];
  }
  for (int c = 0; c < n_classes; ++c)
    if (count[c] == 0)
      throw Error("class " + std::to_string(c) + " has no training example").field("labels");
}

void Classifier::save(ArchiveWriter& archive, const std::string& prefix) const {
  archive.header()[prefix] = {{"type", name()}, {"n_classes", classes_}};
  archive.add(prefix + ".weights", model_.weights);
  archive.add(prefix + ".bias", model_.bias);
  archive.add(prefix + ".examples", examples_);
  Eigen::MatrixXf labels(1, labels_.size());
  for (std::size_t i = 0; i < labels_.size(); ++i) labels(0, i) = static_cast<float>(labels_[i]);
  archive.add(prefix + ".labels", labels);
}

void Classifier::load(const ArchiveReader& archive, const std::string& prefix) {
  const nlohmann::json& header = archive.header();
  try {
    if (!header.contains(prefix) || header.at(prefix).value("type", "") != name())
      throw Error("model file lacks a '" + name() + "' classifier").file(archive.path());
    classes_ = json_integer<int>(header.at(prefix).at("n_classes"));
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("bad classifier header: ") + e.what())
        .file(archive.path())
        .field(prefix);
  } catch (const Error& e) {
    if (e.file()) throw;
    throw Error("bad classifier header: " + e.message()).file(archive.path()).field(prefix);
  }
  model_.weights = archive.matrix(prefix + ".weights");
  model_.bias = archive.matrix(prefix + ".bias");
  examples_ = archive.matrix(prefix + ".examples");
  const Eigen::MatrixXf& labels = archive.matrix(prefix + ".labels");
  labels_.resize(labels.size());
  for (Eigen::Index i = 0; i < labels.size(); ++i) {
    // Checked before the cast: a NaN or a huge float cast to int is undefined.
    if (!(labels(i) >= 0.0f && labels(i) < static_cast<float>(classes_)))
      throw Error("a classifier label is not a class index")
          .file(archive.path())
          .field(prefix + ".labels");
    labels_[i] = static_cast<int>(labels(i));
  }
  if (model_.weights.cols() != classes_ || model_.bias.size() != classes_ ||
      examples_.cols() != labels.size() ||
      (examples_.cols() > 0 && examples_.rows() != model_.weights.rows()))
    throw Error("inconsistent classifier sizes in the model file").file(archive.path());
  check_training_set(examples_, labels_, classes_);
}

std::unique_ptr<Classifier> make_classifier(const ClassifierOptions& options) {
  options.check();
  if (options.type == ClassifierType::rls) return std::make_unique<RlsClassifier>(options);
  return std::make_unique<LinearSvmClassifier>(options);
}

}  // namespace icub::recognition
