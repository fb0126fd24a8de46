// MwlPooler — pooling in the image AND the feature space, Boureau et al. "Ask the locals" [11]
// (paper §3.3, eq. 8); the registry's "mwl".
//
// Fitting learns P feature-space clusters: k-means (learn_dictionary, dictionary.hpp, the same
// VLFeat k-means the dictionary uses) with P centres on the training descriptor sample. Pooling
// assigns every descriptor x_i to its nearest centre p(i) (squared Euclidean distance) and
// max-pools the codes per (spatial cell s, cluster p):
//   ω_{s,p} = max { u_i : i ∈ Y_s, p(i) = p }                                    (eq. 8)
// with the max rule of pooling.hpp (an entry a member did not store counts as 0; an empty
// (cell, cluster) bin pools to 0). z = [ω_{1,1} … ω_{1,P}, ω_{2,1} … ω_{S,P}] ∈ R^{K·S·P}:
// cell-major, cluster-minor, K entries per bin — index (s·P + p)·K + j. With P = 1 this is
// exactly spatial-pyramid max pooling. The size grows as K·S·P: K = 1024, S = 21, P = 16 gives
// 344 064 floats = 1.38 MB per image (`representation_bytes`), which is the method's drawback
// the paper points out (P = 64: 1.4 M entries).
//
// The cluster assignment needs the descriptors, so the pipeline calls pool(encoded, descriptors);
// pool(encoded) alone throws. Cost per image O(M·P·d) for the assignment + O(M·k·L) for pooling
// (M descriptors, k non-zeros per code, L pyramid levels).
//
//   MwlPooler mwl(PoolingOptions{.type = PoolingType::mwl});            // P = 16, levels 0,1,2
//   mwl.fit({encodings, labels, n_classes, descriptor_sample});
//   Representation z = mwl.pool(encoded, descriptors);        // K·21·16 entries
#pragma once

#include "recognition/pooling.hpp"

namespace icub::recognition {

class MwlPooler : public Pooler {
 public:
  explicit MwlPooler(const PoolingOptions& options);
  // Throws: MWL needs the descriptors (use the two-argument form).
  Representation pool(const EncodedImage& encoded) const override;
  Representation pool(const EncodedImage& encoded, const Descriptors& descriptors) const override;
  int output_dimension(int dictionary_size) const override;
  std::string name() const override { return "mwl"; }

  bool needs_fit() const override { return true; }
  void fit(const PoolerTrainingSet& training) override;
  void save(ArchiveWriter& archive, const std::string& prefix) const override;
  void load(const ArchiveReader& archive, const std::string& prefix) override;

  // Bytes of one representation (float32) for a dictionary of K atoms.
  std::size_t representation_bytes(int dictionary_size) const;
  const Eigen::MatrixXf& centres() const { return centres_; }  // d × P, after fit
  // Nearest centre of every column of `descriptors` (d × M).
  std::vector<int> assign(const Eigen::MatrixXf& descriptors) const;

 private:
  int clusters_;
  std::uint64_t seed_;
  std::vector<PyramidGrid> grids_;
  int cells_ = 0;
  Eigen::MatrixXf centres_;        // d × P
  Eigen::VectorXf half_sq_norms_;  // ½||c_p||², for the assignment
};

}  // namespace icub::recognition
