// Exact top-k dot products through a projected upper bound (see bounded_top_products.hpp).
#include "atom_search/bounded_top_products.hpp"

#include <cblas.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "atom_search/scan_kernels.hpp"
#include "common/error.hpp"

namespace icub::recognition::detail {

BoundedTopProducts::BoundedTopProducts(const Eigen::MatrixXf& atoms, int rank, ScanLevel level)
    : atoms_(atoms), kernels_(scan_kernels(level)) {
  const auto d = atoms.rows();
  if (rank < 1 || rank >= d) throw Error("bounded top products: rank must be in [1, d)");
  // Leading eigenvectors of D Dᵀ (in double: the small eigenvalues do not matter, but the basis
  // must be orthonormal for the bound to hold).
  const Eigen::MatrixXd moment = atoms.cast<double>() * atoms.cast<double>().transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(moment);
  if (eigen.info() != Eigen::Success)
    throw Error("bounded top products: eigen-decomposition failed");
  // Eigen sorts eigenvalues in increasing order: the last `rank` columns lead.
  basis_ = eigen.eigenvectors().rightCols(rank).rowwise().reverse().cast<float>();
  const Eigen::MatrixXf projected = basis_.transpose() * atoms;
  if (kernels_.tile_scores_bf16 && rank % 2 == 0) {
    packed_bf16_ = pack_tiles_bf16(projected.data(), rank, static_cast<int>(atoms.cols()));
    for (Eigen::Index a = 0; a < projected.cols(); ++a) {
      double error = 0.0, norm = 0.0;
      for (Eigen::Index i = 0; i < rank; ++i) {
        const double rounded = from_bf16(to_bf16(projected(i, a)));
        error += (projected(i, a) - rounded) * (projected(i, a) - rounded);
        norm += rounded * rounded;
      }
      // Rounded up so that the float bounds stay bounds.
      bf16_atom_error_ = std::max(bf16_atom_error_, static_cast<float>(std::sqrt(error) * 1.001));
      bf16_atom_norm_ = std::max(bf16_atom_norm_, static_cast<float>(std::sqrt(norm) * 1.001));
    }
  } else {
    packed_atoms_ = pack_tiles(projected.data(), rank, static_cast<int>(atoms.cols()));
  }
  tiles_ = static_cast<int>(atoms.cols() + kTileWidth - 1) / kTileWidth;
  residual_norms_ = (atoms - basis_ * projected).colwise().norm().transpose();
  largest_norm_ = atoms.size() ? atoms.colwise().norm().maxCoeff() : 0.0f;
}

void BoundedTopProducts::project_block(const float* block, int count, Scratch& s) const {
  use_single_threaded_blas();
  const int d = static_cast<int>(atoms_.rows()), r = static_cast<int>(basis_.cols());
  const int padded = (count + kGroupColumns - 1) / kGroupColumns * kGroupColumns;
  s.projected.resize(r, padded);
  s.projected.rightCols(padded - count).setZero();
  cblas_sgemm(CblasColMajor, CblasTrans, CblasNoTrans, r, count, d, 1.0f, basis_.data(), d, block,
              d, 0.0f, s.projected.data(), r);
  s.scores.resize(static_cast<std::size_t>(kGroupColumns) * tiles_ * kTileWidth);
  s.candidates.resize(static_cast<std::size_t>(tiles_) * kTileWidth);
  s.slack.assign(static_cast<std::size_t>(padded), 0.0f);
  if (packed_bf16_.empty()) return;
  s.projected_bf16.resize(static_cast<std::size_t>(padded) * r / 2);
  for (int j = 0; j < padded; ++j) {
    double y_norm = 0.0, y_error = 0.0;
    for (int i = 0; i < r; ++i) {
      const double y = s.projected(i, j), rounded = from_bf16(to_bf16(s.projected(i, j)));
      y_norm += y * y;
      y_error += (y - rounded) * (y - rounded);
    }
    for (int p = 0; p < r / 2; ++p)
      s.projected_bf16[static_cast<std::size_t>(j * r / 2 + p)] =
          bf16_pair(s.projected(2 * p, j), s.projected(2 * p + 1, j));
    // |aᵀy − ãᵀỹ| ≤ ||a − ã|| ||y|| + ||ã|| ||y − ỹ||, rounded up; plus the bf16 instructions'
    // flush of sub-normal sums (absolute, tiny).
    s.slack[static_cast<std::size_t>(j)] =
        static_cast<float>(
            (bf16_atom_error_ * std::sqrt(y_norm) + bf16_atom_norm_ * std::sqrt(y_error)) * 1.001) +
        64.0f * std::numeric_limits<float>::min();
  }
}

void BoundedTopProducts::score_group(int group, Scratch& s) const {
  const int r = static_cast<int>(basis_.cols());
  if (!packed_bf16_.empty())
    kernels_.tile_scores_bf16(packed_bf16_.data(), tiles_, r,
                              s.projected_bf16.data() + static_cast<std::ptrdiff_t>(group) * r / 2,
                              s.scores.data());
  else
    kernels_.tile_scores(packed_atoms_.data(), tiles_, r, s.projected.col(group).data(),
                         s.scores.data());
}

void BoundedTopProducts::top_k_of_column(const float* x_data, int j, int g, Scratch& s) const {
  const int size = static_cast<int>(atoms_.cols()), d = static_cast<int>(atoms_.rows());
  const Eigen::Map<const Eigen::VectorXf> x(x_data, d);
  s.best.reset();
  const float x_squared = x.squaredNorm();
  if (x_squared == 0.0f) return;  // low-contrast patch: zero code
  // ||x⊥||² = ||x||² − ||Bᵀx||²; the added 1e-6 ||x||² keeps the bound an upper bound despite
  // the cancellation when x lies almost in the span of B.
  const float x_residual =
      std::sqrt(std::max(0.0f, x_squared - s.projected.col(j).squaredNorm()) + 1e-6f * x_squared);
  const float* scores = s.scores.data() + static_cast<std::ptrdiff_t>(g) * tiles_ * kTileWidth;
  const ScanKernels& kernels = kernels_;

  s.seeds.reset();
  kernels.offer_seeds(s.seeds, scores, size);
  for (int i = 0; i < s.seeds.size(); ++i)
    s.best.offer(s.seeds.index(i), kernels.dot(atoms_.col(s.seeds.index(i)).data(), x_data, d));
  if (s.seeds.size() == size) return;  // K ≤ k: every atom already scored exactly
  // The k-th best of k exact scores is a lower bound on the true k-th best; minus a margin for
  // float rounding: of the projected scores and of the exact dots (worst case about
  // (r + d) · 2⁻²⁴ · ||x|| ||μ||, 1e-5 for d = 128), and of the basis; 3e-5 costs nothing
  // measurable (scores of SIFT are ~0.5).
  const float threshold = s.best.score(s.best.size() - 1) -
                          3e-5f * std::sqrt(x_squared) * largest_norm_ -
                          s.slack[static_cast<std::size_t>(j)];

  // Nearly every atom fails the bound (docs/tuning.md#bce-projection-rank).
  const int count = kernels.indices_above(scores, residual_norms_.data(), x_residual, threshold,
                                          size, s.candidates.data());
  // The candidates' atoms are scattered in memory: ask for all of them before the first dot.
  for (int c = 0; c < count; ++c) {
    const char* atom = reinterpret_cast<const char*>(atoms_.col(s.candidates[c]).data());
    for (int line = 0; line < d * static_cast<int>(sizeof(float)); line += 64)
      __builtin_prefetch(atom + line);
  }
  for (int c = 0; c < count; ++c) {
    const int atom = s.candidates[static_cast<std::size_t>(c)];
    bool seed = false;
    for (int q = 0; q < s.seeds.size(); ++q) seed |= s.seeds.index(q) == atom;
    if (!seed) s.best.offer(atom, kernels.dot(atoms_.col(atom).data(), x_data, d));
  }
}

}  // namespace icub::recognition::detail
