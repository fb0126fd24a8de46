// Sparse coder (eq. 4, feature-sign search): the exact lasso solution of a tiny problem found by
// enumerating every sign pattern; optimality against perturbations on a realistic problem.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "recognition/coder.hpp"
#include "recognition/coding/coder_test_support.hpp"

namespace icub::recognition {
namespace {

double objective(const Eigen::MatrixXd& d, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                 double lambda) {
  return (x - d * u).squaredNorm() + lambda * u.lpNorm<1>();
}

// argmin ||x − D u||² + λ|u|₁ by enumerating the sign pattern θ ∈ {−1, 0, 1}^K: on the support,
// the stationary point of the smooth problem with fixed signs is (D_SᵀD_S)⁻¹(D_Sᵀx − λθ/2); the
// lasso solution is the sign-consistent candidate of lowest objective.
Eigen::VectorXd brute_force_lasso(const Eigen::MatrixXd& d, const Eigen::VectorXd& x,
                                  double lambda) {
  const int k = static_cast<int>(d.cols());
  Eigen::VectorXd best = Eigen::VectorXd::Zero(k);
  double best_value = objective(d, x, best, lambda);
  int patterns = 1;
  for (int i = 0; i < k; ++i) patterns *= 3;
  for (int p = 1; p < patterns; ++p) {
    std::vector<int> support;
    std::vector<double> theta;
    for (int i = 0, code = p; i < k; ++i, code /= 3)
      if (code % 3 != 0) {
        support.push_back(i);
        theta.push_back(code % 3 == 1 ? 1.0 : -1.0);
      }
    const int n = static_cast<int>(support.size());
    Eigen::MatrixXd ds(d.rows(), n);
    Eigen::VectorXd t(n);
    for (int i = 0; i < n; ++i) {
      ds.col(i) = d.col(support[i]);
      t[i] = theta[i];
    }
    const Eigen::VectorXd us =
        (ds.transpose() * ds).ldlt().solve(ds.transpose() * x - 0.5 * lambda * t);
    bool consistent = true;
    for (int i = 0; i < n; ++i) consistent = consistent && us[i] * t[i] > 0;
    if (!consistent) continue;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(k);
    for (int i = 0; i < n; ++i) u[support[i]] = us[i];
    const double value = objective(d, x, u, lambda);
    if (value < best_value) {
      best_value = value;
      best = u;
    }
  }
  return best;
}

TEST(SparseCoder, MatchesBruteForceLassoOnATinyProblem) {
  for (const float lambda : {0.02f, 0.1f, 0.3f}) {
    const auto dictionary = testing::unit_dictionary(6, 7, 21);  // overcomplete-ish, K > d
    const Eigen::MatrixXf x =
        testing::random_descriptors(6, 40, 22) - 0.4f * testing::random_descriptors(6, 40, 23);
    const auto coder =
        make_coder(CoderOptions{.type = CoderType::sc, .lambda = lambda}, dictionary);
    const Codes codes = coder->encode(x);
    const Eigen::MatrixXd d = dictionary->atoms.cast<double>();
    int non_trivial = 0;
    for (int c = 0; c < x.cols(); ++c) {
      const Eigen::VectorXd xc = x.col(c).cast<double>();
      const Eigen::VectorXd expected = brute_force_lasso(d, xc, lambda);
      const Eigen::VectorXd got = testing::dense_column(codes, c).cast<double>();
      EXPECT_LT((got - expected).lpNorm<Eigen::Infinity>(), 1e-4)
          << "λ " << lambda << " descriptor " << c << "\n got " << got.transpose() << "\n want "
          << expected.transpose();
      EXPECT_NEAR(objective(d, xc, got, lambda), objective(d, xc, expected, lambda), 1e-5);
      non_trivial += expected.count() >= 2 ? 1 : 0;
    }
    EXPECT_GT(non_trivial, 5) << "the problem should exercise multi-atom supports";
  }
}

TEST(SparseCoder, NoPerturbationLowersTheObjective) {
  const auto dictionary = testing::unit_dictionary(128, 256, 5);
  const Eigen::MatrixXf x = testing::random_descriptors(128, 20, 6);
  const float lambda = 0.1f;
  const Codes codes = make_coder(CoderOptions{.type = CoderType::sc}, dictionary)->encode(x);
  const Eigen::MatrixXd d = dictionary->atoms.cast<double>();
  std::mt19937 generator(1);
  std::uniform_int_distribution<int> atom(0, 255);
  for (int c = 0; c < x.cols(); ++c) {
    const Eigen::VectorXd xc = x.col(c).cast<double>();
    const Eigen::VectorXd u = testing::dense_column(codes, c).cast<double>();
    const double value = objective(d, xc, u, lambda);
    EXPECT_GT(u.count(), 0);
    EXPECT_LE(u.count(), 128) << "a lasso solution has at most d non-zeros";
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd v = u;
      v[atom(generator)] += (trial % 2 ? 1e-3 : -1e-3);
      EXPECT_GE(objective(d, xc, v, lambda), value - 1e-9);
    }
  }
}

TEST(SparseCoder, ZeroDescriptorAndLargeLambdaGiveZeroCodes) {
  const auto dictionary = testing::unit_dictionary(16, 32, 2);
  Eigen::MatrixXf x = testing::random_descriptors(16, 4, 3);
  x.col(2).setZero();
  const Codes codes = make_coder(CoderOptions{.type = CoderType::sc}, dictionary)->encode(x);
  EXPECT_EQ(testing::dense_column(codes, 2).squaredNorm(), 0.0f);
  EXPECT_GT(testing::dense_column(codes, 1).squaredNorm(), 0.0f);
  // u = 0 is optimal when λ ≥ 2 max |Dᵀx| (here |μᵀx| ≤ 1).
  const Codes none =
      make_coder(CoderOptions{.type = CoderType::sc, .lambda = 2.0f}, dictionary)->encode(x);
  EXPECT_EQ(none.nonZeros(), 0);
}

}  // namespace
}  // namespace icub::recognition
