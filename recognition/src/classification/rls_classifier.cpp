// One-vs-all regularised least squares in the dual, with incremental Cholesky updates (see
// classifier.hpp for the equations and the cost of each update).
#include <Eigen/Cholesky>
#include <algorithm>

#include "common/error.hpp"
#include "recognition/classifier.hpp"

namespace icub::recognition {

RlsClassifier::RlsClassifier(ClassifierOptions options) : options_(std::move(options)) {
  options_.check();
}

void RlsClassifier::fit(const Eigen::MatrixXf& X, const std::vector<int>& labels, int n_classes) {
  check_training_set(X, labels, n_classes);
  examples_ = X;
  labels_ = labels;
  classes_ = n_classes;
  const Eigen::MatrixXd Xd = X.cast<double>();
  gram_ = Xd.transpose() * Xd;
  gram_.array() += 1.0;  // bias feature
  refactor();
  solve();
}

void RlsClassifier::add_examples(const Eigen::MatrixXf& X, const std::vector<int>& labels,
                                 int n_classes) {
  if (examples_.cols() == 0) return fit(X, labels, n_classes);
  if (X.rows() != examples_.rows())
    throw Error("new examples have a different dimension").field("X");
  std::vector<int> all_labels = labels_;
  all_labels.insert(all_labels.end(), labels.begin(), labels.end());
  const int all_classes = std::max(n_classes, classes_);
  Eigen::MatrixXf all(X.rows(), examples_.cols() + X.cols());
  all << examples_, X;
  check_training_set(all, all_labels, all_classes);

  const Eigen::Index n = examples_.cols(), m = X.cols();
  const Eigen::MatrixXd old_examples = examples_.cast<double>();
  const Eigen::MatrixXd new_examples = X.cast<double>();
  // New Gram blocks: O(n m D + m² D).
  Eigen::MatrixXd g12 = old_examples.transpose() * new_examples;
  g12.array() += 1.0;
  Eigen::MatrixXd g22 = new_examples.transpose() * new_examples;
  g22.array() += 1.0;
  // Extend L = [L11 0; L21 L22]: L21ᵀ = L11⁻¹ G12 (O(n² m)), L22 = chol(G22 + λI − L21 L21ᵀ).
  const Eigen::MatrixXd l21t = factor_.triangularView<Eigen::Lower>().solve(g12);
  Eigen::MatrixXd schur = g22 - l21t.transpose() * l21t;
  schur.diagonal().array() += options_.lambda;
  const Eigen::LLT<Eigen::MatrixXd> l22(schur);
  if (l22.info() != Eigen::Success)
    throw Error("RLS update lost positive definiteness (increase lambda)")
        .field("classifier.lambda");

  Eigen::MatrixXd gram(n + m, n + m);
  gram << gram_, g12, g12.transpose(), g22;
  Eigen::MatrixXd factor = Eigen::MatrixXd::Zero(n + m, n + m);
  factor.topLeftCorner(n, n) = factor_;
  factor.bottomLeftCorner(m, n) = l21t.transpose();
  factor.bottomRightCorner(m, m) = l22.matrixL();
  gram_ = std::move(gram);
  factor_ = std::move(factor);
  examples_ = std::move(all);
  labels_ = std::move(all_labels);
  classes_ = all_classes;
  solve();
}

void RlsClassifier::forget_class(int c) {
  if (c < 0 || c >= classes_) throw Error("no class " + std::to_string(c)).field("class");
  std::vector<Eigen::Index> keep;
  for (std::size_t i = 0; i < labels_.size(); ++i)
    if (labels_[i] != c) keep.push_back(static_cast<Eigen::Index>(i));
  const auto n = static_cast<Eigen::Index>(keep.size());
  Eigen::MatrixXf kept(examples_.rows(), n);
  Eigen::MatrixXd gram(n, n);
  std::vector<int> kept_labels;
  for (Eigen::Index i = 0; i < n; ++i) {
    kept.col(i) = examples_.col(keep[i]);
    kept_labels.push_back(labels_[keep[i]] - (labels_[keep[i]] > c ? 1 : 0));
    for (Eigen::Index j = 0; j < n; ++j) gram(i, j) = gram_(keep[i], keep[j]);
  }
  examples_ = std::move(kept);
  labels_ = std::move(kept_labels);
  gram_ = std::move(gram);
  --classes_;
  if (classes_ == 0) {
    factor_.resize(0, 0);
    model_ = LinearModel{Eigen::MatrixXf(examples_.rows(), 0), Eigen::VectorXf(0)};
    return;
  }
  refactor();
  solve();
}

void RlsClassifier::refactor() {
  Eigen::MatrixXd regularised = gram_;
  regularised.diagonal().array() += options_.lambda;
  const Eigen::LLT<Eigen::MatrixXd> llt(regularised);
  if (llt.info() != Eigen::Success)
    throw Error("RLS Gram matrix is not positive definite (increase lambda)")
        .field("classifier.lambda");
  factor_ = llt.matrixL();
}

void RlsClassifier::solve() {
  const Eigen::Index n = examples_.cols();
  Eigen::MatrixXd targets = Eigen::MatrixXd::Constant(n, classes_, -1.0);
  for (Eigen::Index i = 0; i < n; ++i) targets(i, labels_[i]) = 1.0;
  Eigen::MatrixXd dual = factor_.triangularView<Eigen::Lower>().solve(targets);  // L⁻¹ Y
  factor_.transpose().triangularView<Eigen::Upper>().solveInPlace(dual);  // A = L⁻ᵀL⁻¹Y
  model_.weights = (examples_.cast<double>() * dual).cast<float>();       // W = X A
  model_.bias = dual.colwise().sum().transpose().cast<float>();           // b = 1ᵀ A
}

void RlsClassifier::load(const ArchiveReader& archive, const std::string& prefix) {
  Classifier::load(archive, prefix);
  const Eigen::MatrixXd Xd = examples_.cast<double>();
  gram_ = Xd.transpose() * Xd;
  gram_.array() += 1.0;
  refactor();  // the saved W, b stay as written; the factor is for later updates
}

}  // namespace icub::recognition
