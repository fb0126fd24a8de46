// Internal building blocks shared by the coders (not a public header).
//
// - `for_each_product_block`: the dot products P = Dᵀ X between all atoms and all descriptors,
//   computed block by block of columns with OpenBLAS sgemm (single-threaded per call) so that a
//   block of P stays in cache while a coder consumes it.
// - `TopK`: the k best scores of one column in a single pass (k ≪ K), identical in result to a
//   partial sort (`offer_all` skips hopeless blocks of scores with SSE2).
// - `CodeWriter`: writes K × M sparse codes column by column without reallocation.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "recognition/types.hpp"

namespace icub::recognition::detail {

// Sets OpenBLAS to one thread per call, once per process (callers parallelise over images).
void use_single_threaded_blas();

// out (K × count) = atomsᵀ (d × K) · descriptors (d × count, contiguous columns).
void atom_products(const Eigen::MatrixXf& atoms, const float* descriptors, int count,
                   Eigen::MatrixXf& out);

// Calls visit(first_column, block) for consecutive column blocks of X, where block(:, j) holds the
// K dot products of atoms with descriptor first_column + j.
template <class Visit>
void for_each_product_block(const Eigen::MatrixXf& atoms, const Eigen::MatrixXf& descriptors,
                            Visit&& visit) {
  constexpr int block_columns = 128;
  Eigen::MatrixXf block;
  for (Eigen::Index first = 0; first < descriptors.cols(); first += block_columns) {
    const int count =
        static_cast<int>(std::min<Eigen::Index>(block_columns, descriptors.cols() - first));
    atom_products(atoms, descriptors.data() + first * descriptors.rows(), count, block);
    visit(static_cast<int>(first), block);
  }
}

inline bool is_zero_descriptor(const Eigen::MatrixXf& descriptors, Eigen::Index column) {
  return (descriptors.col(column).array() == 0.0f).all();
}

// The k largest (index, score) pairs seen, best first. k ≤ kMaxK.
class TopK {
 public:
  static constexpr int kMaxK = 64;
  explicit TopK(int k) : k_(k) {}
  void reset() { size_ = 0; }
  // True when offer(·, score) would change the top k.
  bool would_accept(float score) const { return size_ < k_ || score > scores_[size_ - 1]; }
  void offer(int index, float score) {
    if (!would_accept(score)) return;
    int position = size_ < k_ ? size_++ : k_ - 1;
    while (position > 0 && scores_[position - 1] < score) {
      scores_[position] = scores_[position - 1];
      indices_[position] = indices_[position - 1];
      --position;
    }
    scores_[position] = score;
    indices_[position] = index;
  }
  // Offers scores[0 .. n) with indices 0 .. n−1. Blocks of 8 scores that cannot enter the top k
  // are skipped with one SSE2 comparison (baseline x86-64), which is most of them once k are held.
  void offer_all(const float* scores, int n) {
    int i = 0;
    for (; i < n && size_ < k_; ++i) offer(i, scores[i]);
#if defined(__SSE2__)
    for (; i + 8 <= n; i += 8) {
      const __m128 threshold = _mm_set1_ps(scores_[k_ - 1]);
      const __m128 above = _mm_or_ps(_mm_cmpgt_ps(_mm_loadu_ps(scores + i), threshold),
                                     _mm_cmpgt_ps(_mm_loadu_ps(scores + i + 4), threshold));
      if (_mm_movemask_ps(above) == 0) continue;
      for (int j = i; j < i + 8; ++j) offer(j, scores[j]);
    }
#endif
    for (; i < n; ++i) offer(i, scores[i]);
  }
  int size() const {
    return size_;
  }
  int capacity() const {
    return k_;
  }
  int index(int i) const {
    return indices_[i];
  }
  float score(int i) const {
    return scores_[i];
  }

 private:
  int k_;
  int size_ = 0;
  std::array<float, kMaxK> scores_{};
  std::array<int, kMaxK> indices_{};
};

// Builds a K × M compressed sparse code matrix column by column (columns in order).
class CodeWriter {
 public:
  CodeWriter(int atoms, int columns, int per_column) : codes_(atoms, columns) {
    codes_.reserve(static_cast<Eigen::Index>(columns) * per_column);
  }
  // Entries of one column, any order; zero values are dropped.
  void write_column(int column, std::vector<std::pair<int, float>>& entries) {
    while (next_column_ < column) codes_.startVec(next_column_++);
    codes_.startVec(next_column_++);
    std::sort(entries.begin(), entries.end());
    for (const auto& [row, value] : entries)
      if (value != 0.0f) codes_.insertBack(row, column) = value;
  }
  Codes finish() {
    while (next_column_ < codes_.cols()) codes_.startVec(next_column_++);
    codes_.finalize();
    return std::move(codes_);
  }

 private:
  Codes codes_;
  int next_column_ = 0;
};

}  // namespace icub::recognition::detail
