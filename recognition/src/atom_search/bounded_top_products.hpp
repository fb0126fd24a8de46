// BoundedTopProducts — the exact k largest dot products μᵀx over all atoms, without computing all
// of them in full (internal to the exact BCE coder; not a public header).
//
// Why: exact BCE needs only the top k of Dᵀx, not Dᵀx. Atoms and descriptors are rotated onto
// the r leading principal directions of the atoms (B, d × r, from the eigenvectors of D Dᵀ);
// then for every atom
//   μᵀx = (Bᵀμ)ᵀ(Bᵀx) + μ⊥ᵀx⊥ ≤ (Bᵀμ)ᵀ(Bᵀx) + ||μ⊥|| ||x⊥||     (Cauchy–Schwarz on the rest).
// One r-dimensional product (K × r × M instead of K × d × M) gives every atom's projected score
// (computed kGroupColumns descriptors at a time by a tiled kernel, so that the scores stay in the
// L1 cache for the two scans that follow, instead of a K × 128 block of an sgemm in L2);
// k seed atoms with high projected scores (ScanKernels::offer_seeds) are scored exactly, their
// k-th score τ is a lower bound on the true k-th best (for any k atoms), and only atoms whose
// upper bound reaches τ are scored exactly (a 128-D dot each).
// The result is the exact top k (a small margin covers float rounding). Where the CPU has AVX-512
// BF16, the projected product runs in bfloat16 (twice as fast) and the threshold is lowered by a
// bound on that rounding: |aᵀy − ãᵀỹ| ≤ ||a − ã|| ||y|| + ||ã|| ||y − ỹ||. The larger r, the fewer
// atoms reach τ (docs/tuning.md#bce-projection-rank: the coder uses r = 48).
//
//   BoundedTopProducts top(dictionary.atoms, /*rank=*/48);
//   top.for_each_top_k(descriptors, 5, [&](int column, const TopK& best) { ... });
#pragma once

#include <Eigen/Core>
#include <vector>

#include "atom_search/coding_kernels.hpp"
#include "atom_search/scan_kernels.hpp"

namespace icub::recognition::detail {

class BoundedTopProducts {
 public:
  // atoms: d × K; rank < d. `level` chooses the kernels (tests compare every level).
  BoundedTopProducts(const Eigen::MatrixXf& atoms, int rank, ScanLevel level = best_scan_level());

  // Calls visit(column, best) for every column of `descriptors` (d × M) in order, where best holds
  // the k largest μᵀx, best first, with exact values (empty for a zero descriptor).
  template <class Visit>
  void for_each_top_k(const Eigen::MatrixXf& descriptors, int k, Visit&& visit) const {
    constexpr int block_columns = 128;
    Scratch scratch(k);
    for (Eigen::Index first = 0; first < descriptors.cols(); first += block_columns) {
      const int count =
          static_cast<int>(std::min<Eigen::Index>(block_columns, descriptors.cols() - first));
      const float* block = descriptors.data() + first * descriptors.rows();
      project_block(block, count, scratch);
      for (int group = 0; group < count; group += kGroupColumns) {
        score_group(group, scratch);
        for (int j = group; j < std::min(count, group + kGroupColumns); ++j) {
          top_k_of_column(block + static_cast<Eigen::Index>(j) * descriptors.rows(), j, j - group,
                          scratch);
          visit(static_cast<int>(first) + j, scratch.best);
        }
      }
    }
  }

 private:
  struct Scratch {
    explicit Scratch(int k) : seeds(k), best(k) {}
    Eigen::MatrixXf projected;  // r × (count rounded up to kGroupColumns, zero pads): Bᵀ X
    std::vector<std::uint32_t> projected_bf16;  // the same as bf16 pairs (bf16 kernels only)
    std::vector<float> slack;   // per column: bound on the bf16 rounding error of its scores
    std::vector<float> scores;  // kGroupColumns rows of K' (K rounded up to kTileWidth) scores
    TopK seeds, best;
    std::vector<int> candidates;  // atoms whose bound reaches the threshold
  };
  void project_block(const float* block, int count, Scratch& s) const;
  void score_group(int group, Scratch& s) const;
  // Column j of the block, whose projected scores are row g of s.scores.
  void top_k_of_column(const float* x, int j, int g, Scratch& s) const;

  const Eigen::MatrixXf& atoms_;     // d × K (the dictionary outlives the coder that owns this)
  Eigen::MatrixXf basis_;            // d × r, orthonormal columns
  std::vector<float> packed_atoms_;  // Bᵀ D in tiles (scan_kernels.hpp), or in bf16:
  std::vector<std::uint16_t> packed_bf16_;
  float bf16_atom_error_ = 0.0f;  // max over atoms of ||a − bf16(a)|| (a = Bᵀμ)
  float bf16_atom_norm_ = 0.0f;   // max over atoms of ||bf16(a)||
  int tiles_ = 0;
  Eigen::VectorXf residual_norms_;  // ||μ⊥|| per atom, computed directly (no cancellation)
  const ScanKernels& kernels_;
  float largest_norm_ = 0.0f;
};

}  // namespace icub::recognition::detail
