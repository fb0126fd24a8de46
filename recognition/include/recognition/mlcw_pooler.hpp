// MlcwPooler — Mid-Level Classification Weights, the paper's supervised pooling (§3.3–3.4,
// eq. 9–15); the registry's "mlcw" (z = [Φ, Ψ]) and "mlcw-fsr" (z = Ψ, no spatial pyramid).
//
// Mid-level descriptors: the codes in each cell s of one pyramid level l (default 4: 16×16
// cells) are max-pooled into φ_s ∈ R^K and l2-normalised (an empty cell stays 0). Fitting
// trains N one-vs-all linear SVMs (train_linear_svm, classifier.hpp: liblinear L2-loss, C =
// pooling.mlcw_c) on the non-empty cell descriptors of the training images, each labelled with
// its image's class. Their scores f_p(φ_s) become confidences
//   w_s^p = clamp((f_p(φ_s) + 1) / 2, 0, 1).
// Why this map: the paper wants w_s^p ≈ P(class p | φ_s) and argues that least squares with 0/1
// targets estimates it (§3.4). liblinear's squared-hinge SVM with ±1 targets has the same
// population minimiser on [−1, 1] as least squares, f* = 2·P(y = 1 | φ) − 1 (minimise
// η(1−f)² + (1−η)(1+f)²), so (f + 1)/2 is that probability estimate, clipped to [0, 1] where the
// finite-sample score overshoots. It is non-negative (a weighted max of non-negative codes stays
// meaningful), needs no extra fitting (unlike Platt scaling) and keeps classes independent
// (unlike a softmax, which would make a cell weak for every class when two classes both see it).
// pooling.mlcw_confidence picks another map for the ablation (pooling.hpp): the raw scores cut
// at 0 and 1, a softmax over the cell's classes, or the cell's best class alone; none beat this
// map by more than half a point on a measured set, and each lost more elsewhere
// (docs/benchmarks.md#ablation).
//
// Feature-space representation, eq. 13–14: every code u_i of a descriptor in cell s is weighted
// by w_s^p for each class bin p and Ψ_p(j) = max_i w_s(i)^p u_i(j), with the max rule of
// pooling.hpp; Ψ = [Ψ_1 … Ψ_N] ∈ R^{KN}. Spatial pyramid, eq. 9/11: Φ = max pooling over
// pooling.levels (usually 0,1,2; S cells). "mlcw": z = [√d_S Φ/‖Φ‖, √d_P Ψ/‖Ψ‖] ∈ R^{K(S+N)},
// so the linear kernel on z is d_S K_S + d_P K_P on the l2-normalised blocks (eq. 15, d_S + d_P
// = 1; the pipeline's later l2 then leaves z unchanged; a power exponent α ≠ 1 applied after
// turns the weights into d^α). combine "concat": d_S = d_P = ½ (equal weights). combine "mkl":
// d_S is LEARNED by a validated grid over {0.1, 0.3, 0.5, 0.7, 0.9} — for each candidate, a
// grouped k-fold (k = mlcw_folds) cross-validation of one-vs-all linear SVMs (C = 1) on the
// training representations, best mean per-class accuracy wins (ties: closer to ½). That is a
// grid approximation of two-kernel MKL, NOT SimpleMKL [73].
//
// No leak of training scores (cross-fitting): the training images are dealt into F =
// mlcw_folds folds by group (grouped_folds in pooling.hpp: a sequence, an instance or an image with
// its flip stays in one fold; seeded by pooling.seed); the weights of an image in fold f come from
// mid-level SVMs trained on the other folds only, while every other image (test images, images
// added later) uses the SVMs trained on all training images. The pipeline re-pools the training
// images through the ordinary `pool`, so the pooler recognises them by a 64-bit fingerprint of
// their codes (FNV-1a over indices and values) recorded at fit time. The fold models and
// fingerprints are saved with the model, so a loaded pipeline pools exactly alike.
//
// Cost per image: O(M·k·L) for Φ, O(M·k + p·K·N) for the weights, O(M·k·N) for Ψ (M
// descriptors, k non-zeros per code, p = 4^l cells) — linear in M, no distance to P centres.
//
//   MlcwPooler mlcw(PoolingOptions{.type = PoolingType::mlcw}, /*with_spatial_pyramid=*/true);
//   mlcw.fit({encodings, labels, n_classes, descriptor_sample});
//   Representation z = mlcw.pool(encoded);                     // K·(21 + N) entries
#pragma once

#include <nlohmann/json.hpp>
#include <unordered_map>

#include "recognition/classifier.hpp"
#include "recognition/pooling.hpp"

namespace icub::recognition {

// The confidence map of the mid-level scores (see the top of this file).
inline float mlcw_confidence(float score) {
  return std::min(1.0f, std::max(0.0f, 0.5f * (score + 1.0f)));
}

// The confidences of a cell-score matrix (N classes × cells) under `map`; column by column for
// the maps that compare classes (softmax, argmax: ties go to the lower class).
Eigen::MatrixXf mlcw_confidences(const Eigen::MatrixXf& scores, MlcwConfidence map);

// Ψ (eq. 14) for codes whose descriptors lie in the cells of `grid`, given the confidences
// `weights` (N × cells): Ψ_p(j) = max_i weights(p, cell(i)) · u_i(j). Exposed for tests.
Representation weighted_feature_space_pool(const EncodedImage& encoded, const PyramidGrid& grid,
                                           const Eigen::MatrixXf& weights);

// How well the mid-level confidences of some images agree with their labels, over their non-empty
// cells: the mean confidence of the image's own class, the mean of the highest other class, and
// the fraction of cells where the own class is highest. Training images are scored with their
// cross-fitted weights, so without a leak their summary matches the test images'.
struct MidLevelAgreement {
  double own = 0;
  double best_other = 0;
  double own_on_top = 0;  // fraction of cells
  std::size_t cells = 0;
  std::size_t images = 0;
};
// {"own", "best_other", "own_on_top", "cells", "images"}
nlohmann::json to_json(const MidLevelAgreement& agreement);

class MlcwPooler : public Pooler {
 public:
  MlcwPooler(const PoolingOptions& options, bool with_spatial_pyramid);
  Representation pool(const EncodedImage& encoded) const override;
  // K·(S + N) ("mlcw") or K·N ("mlcw-fsr"); throws before fit (N is learned).
  int output_dimension(int dictionary_size) const override;
  std::string name() const override { return with_pyramid_ ? "mlcw" : "mlcw-fsr"; }

  bool needs_fit() const override { return true; }
  void fit(const PoolerTrainingSet& training) override;
  void save(ArchiveWriter& archive, const std::string& prefix) const override;
  void load(const ArchiveReader& archive, const std::string& prefix) override;

  // Max-pooled, l2-normalised mid-level descriptors of the image's 2^l × 2^l cells: K × cells.
  Eigen::MatrixXf cell_descriptors(const EncodedImage& encoded) const;
  // Confidences w (N × cells) the pooler uses for this image (fold model for a training image).
  Eigen::MatrixXf cell_weights(const EncodedImage& encoded) const;
  // Blocks before combining: Φ (K·S, unnormalised) and Ψ (K·N, unnormalised).
  Representation spatial_block(const EncodedImage& encoded) const;
  Representation feature_space_block(const EncodedImage& encoded) const;

  int n_classes() const { return n_classes_; }
  double spatial_weight() const { return spatial_weight_; }  // d_S (d_P = 1 − d_S)
  // combine "mkl": the validation accuracy of each candidate d_S, as (d_S, accuracy).
  const std::vector<std::pair<double, double>>& mkl_validation() const { return validation_; }
  const std::vector<int>& training_folds() const { return training_folds_; }
  const LinearModel& mid_level_model() const { return full_model_; }
  const LinearModel& fold_model(int f) const { return fold_models_.at(f); }
  // Fold of a training image recognised by its codes, −1 for any other image.
  int training_fold_of(const EncodedImage& encoded) const;
  // Needs at least two classes; `labels` index the classes of fit.
  MidLevelAgreement agreement(const std::vector<EncodedImage>& encoded,
                              const std::vector<int>& labels) const;

 private:
  const LinearModel& model_for(const EncodedImage& encoded) const;
  Representation combine(const Representation& phi, const Representation& psi) const;
  void learn_spatial_weight(const PoolerTrainingSet& training);

  PoolingOptions options_;
  bool with_pyramid_;
  PyramidGrid mid_grid_;
  int cells_ = 0;  // S of the spatial pyramid
  int n_classes_ = 0;
  double spatial_weight_ = 0.5;
  std::vector<std::pair<double, double>> validation_;
  LinearModel full_model_;
  std::vector<LinearModel> fold_models_;
  std::vector<int> training_folds_;
  std::unordered_map<std::uint64_t, int> fold_by_fingerprint_;
};

// FNV-1a fingerprint of an encoding (size, code indices and values).
std::uint64_t encoding_fingerprint(const EncodedImage& encoded);

}  // namespace icub::recognition
