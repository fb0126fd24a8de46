// Sparse coding, eq. 4: u = argmin ||x − D u||² + λ ||u||₁, solved exactly per descriptor by the
// feature-sign search of Lee, Battle, Raina & Ng (NIPS 2007). With G = DᵀD (precomputed) and
// b = Dᵀx (one matrix product for all descriptors), the objective is uᵀGu − 2bᵀu + λ|u|₁ + const:
//   1. from the zero entries, activate the one with the largest |∂/∂u_i| if it exceeds λ, with
//      sign θ_i = −sign(∂/∂u_i);
//   2. feature-sign step: on the active set A solve G_AA û = b_A − λθ_A/2, then line-search the
//      segment from the current u to û, at û and at every point where an entry changes sign,
//      keeping the lowest objective; drop entries that became 0; repeat until the active entries
//      are optimal (∂/∂u_j + λ sign(u_j) = 0);
//   3. stop when every zero entry satisfies |∂/∂u_i| ≤ λ, else go to 1.
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>

#include "atom_search/coding_kernels.hpp"
#include "coding/coders.hpp"

namespace icub::recognition::detail {
namespace {

class SparseCoder final : public Coder {
 public:
  SparseCoder(const CoderOptions& options, std::shared_ptr<const Dictionary> dictionary)
      : lambda_(options.lambda), dictionary_(std::move(dictionary)) {
    const Eigen::MatrixXd atoms = dictionary_->atoms.cast<double>();
    gram_ = atoms.transpose() * atoms;
  }

  Codes encode(const Eigen::MatrixXf& descriptors) const override {
    const int columns = static_cast<int>(descriptors.cols());
    CodeWriter writer(dictionary_->size(), columns, 8);
    std::vector<std::pair<int, float>> entries;
    Scratch scratch;
    for_each_product_block(
        dictionary_->atoms, descriptors, [&](int first, const Eigen::MatrixXf& p) {
          for (int j = 0; j < p.cols(); ++j) {
            const int column = first + j;
            entries.clear();
            if (!is_zero_descriptor(descriptors, column)) {
              solve(p.col(j).cast<double>(), scratch);
              for (size_t i = 0; i < scratch.active.size(); ++i)
                entries.emplace_back(scratch.active[i], static_cast<float>(scratch.values[i]));
            }
            writer.write_column(column, entries);
          }
        });
    return writer.finish();
  }
  std::string name() const override { return "sc"; }
  int dictionary_size() const override { return dictionary_->size(); }

 private:
  struct Scratch {
    std::vector<int> active;     // indices of the active (non-zero) entries
    std::vector<double> values;  // their values
    Eigen::VectorXd gradient;    // 2 (G u − b), all K entries
  };

  static double sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

  // uᵀ G_AA u − 2 b_Aᵀ u + λ|u|₁ on the active set.
  double objective(const std::vector<int>& active, const Eigen::VectorXd& u,
                   const Eigen::VectorXd& b) const {
    double value = 0.0;
    for (size_t i = 0; i < active.size(); ++i) {
      double row = 0.0;
      for (size_t j = 0; j < active.size(); ++j) row += gram_(active[i], active[j]) * u[j];
      value += u[i] * row - 2.0 * b[active[i]] * u[i] + lambda_ * std::abs(u[i]);
    }
    return value;
  }

  void update_gradient(const Eigen::VectorXd& b, Scratch& s) const {
    s.gradient = -2.0 * b;
    for (size_t i = 0; i < s.active.size(); ++i)
      s.gradient.noalias() += (2.0 * s.values[i]) * gram_.col(s.active[i]);
  }

  void solve(const Eigen::VectorXd& b, Scratch& s) const {
    const int size = dictionary_->size();
    const double tolerance = 1e-9 * std::max(1.0, static_cast<double>(lambda_));
    s.active.clear();
    s.values.clear();
    std::vector<char> is_active(size, 0);
    const int max_outer = 10 * std::min(size, dictionary_->dimension()) + 10;
    for (int outer = 0; outer < max_outer; ++outer) {
      update_gradient(b, s);
      int chosen = -1;
      double largest = lambda_ * (1.0 + 1e-9) + tolerance;
      for (int k = 0; k < size; ++k)
        if (!is_active[k] && std::abs(s.gradient[k]) > largest) {
          largest = std::abs(s.gradient[k]);
          chosen = k;
        }
      if (chosen < 0) return;  // every zero entry is optimal, and the active ones are
      s.active.push_back(chosen);
      s.values.push_back(0.0);
      is_active[chosen] = 1;
      std::vector<double> theta(s.active.size());
      for (size_t i = 0; i + 1 < s.active.size(); ++i) theta[i] = sign(s.values[i]);
      theta.back() = -sign(s.gradient[chosen]);
      feature_sign_steps(b, theta, is_active, s);
    }
  }

  void feature_sign_steps(const Eigen::VectorXd& b, std::vector<double> theta,
                          std::vector<char>& is_active, Scratch& s) const {
    for (int inner = 0; inner < 1000 && !s.active.empty(); ++inner) {
      const int n = static_cast<int>(s.active.size());
      Eigen::MatrixXd g(n, n);
      Eigen::VectorXd rhs(n), current(n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) g(i, j) = gram_(s.active[i], s.active[j]);
        rhs[i] = b[s.active[i]] - 0.5 * lambda_ * theta[i];
        current[i] = s.values[i];
      }
      Eigen::LDLT<Eigen::MatrixXd> ldlt(g);
      Eigen::VectorXd target = ldlt.solve(rhs);
      if (ldlt.info() != Eigen::Success || !target.allFinite() || !ldlt.isPositive())
        target = g.completeOrthogonalDecomposition().solve(rhs);
      // Line search over û and the sign-change points of the segment current → û.
      double best_t = 1.0;
      double best_value = objective(s.active, target, b);
      for (int i = 0; i < n; ++i) {
        if (current[i] == 0.0 || sign(target[i]) == sign(current[i])) continue;
        const double t = current[i] / (current[i] - target[i]);
        const Eigen::VectorXd point = current + t * (target - current);
        const double value = objective(s.active, point, b);
        if (value < best_value) {
          best_value = value;
          best_t = t;
        }
      }
      Eigen::VectorXd next = current + best_t * (target - current);
      for (int i = 0; i < n; ++i)
        if (current[i] != 0.0 && sign(target[i]) != sign(current[i]) &&
            std::abs(current[i] / (current[i] - target[i]) - best_t) < 1e-15)
          next[i] = 0.0;
      // Keep the non-zero entries.
      std::vector<int> active;
      std::vector<double> values;
      theta.clear();
      for (int i = 0; i < n; ++i) {
        if (std::abs(next[i]) > 1e-15) {
          active.push_back(s.active[i]);
          values.push_back(next[i]);
          theta.push_back(sign(next[i]));
        } else {
          is_active[s.active[i]] = 0;
        }
      }
      s.active = std::move(active);
      s.values = std::move(values);
      // Optimality of the non-zero entries: 2 (G u − b)_j + λ sign(u_j) = 0.
      bool optimal = true;
      for (size_t i = 0; i < s.active.size() && optimal; ++i) {
        double gradient = -2.0 * b[s.active[i]];
        for (size_t j = 0; j < s.active.size(); ++j)
          gradient += 2.0 * gram_(s.active[i], s.active[j]) * s.values[j];
        optimal = std::abs(gradient + lambda_ * theta[i]) <= 1e-7 * std::max(1.0, double(lambda_));
      }
      if (optimal) return;
    }
  }

  double lambda_;
  std::shared_ptr<const Dictionary> dictionary_;
  Eigen::MatrixXd gram_;  // DᵀD, K × K
};

}  // namespace

std::unique_ptr<Coder> make_sparse_coder(const CoderOptions& options,
                                         std::shared_ptr<const Dictionary> dictionary) {
  return std::make_unique<SparseCoder>(options, std::move(dictionary));
}

}  // namespace icub::recognition::detail
