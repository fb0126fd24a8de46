// LLC coder (eq. 5, approximated LLC): k non-zeros at the k nearest atoms, summing to 1, equal to
// the closed-form constrained least squares solution.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <numeric>

#include "recognition/coder.hpp"
#include "recognition/coding/coder_test_support.hpp"

namespace icub::recognition {
namespace {

TEST(LlcCoder, KNonZerosAtTheNearestAtomsSummingToOne) {
  const auto dictionary = testing::unit_dictionary(32, 100, 8);
  const Eigen::MatrixXf x = testing::random_descriptors(32, 200, 9);
  const auto coder = make_coder(CoderOptions{.type = CoderType::llc}, dictionary);
  EXPECT_EQ(coder->name(), "llc");
  const Codes codes = coder->encode(x);
  for (int c = 0; c < x.cols(); ++c) {
    const Eigen::VectorXf u = testing::dense_column(codes, c);
    EXPECT_EQ(u.count(), 5);
    EXPECT_NEAR(u.sum(), 1.0f, 1e-5f);
    const Eigen::VectorXf distances =
        (dictionary->atoms.colwise() - x.col(c)).colwise().squaredNorm().transpose();
    std::vector<int> order(distances.size());
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + 5, order.end(),
                      [&](int a, int b) { return distances[a] < distances[b]; });
    for (int i = 0; i < 5; ++i) EXPECT_NE(u[order[i]], 0.0f) << "descriptor " << c;
  }
}

TEST(LlcCoder, WeightsSolveTheRegularisedLocalSystem) {
  const auto dictionary = testing::unit_dictionary(16, 40, 3);
  const Eigen::MatrixXf x = testing::random_descriptors(16, 10, 4);
  const float ridge = 1e-4f;
  const Codes codes =
      make_coder(CoderOptions{.type = CoderType::llc, .neighbours = 3, .llc_ridge = ridge},
                 dictionary)
          ->encode(x);
  for (int c = 0; c < x.cols(); ++c) {
    std::vector<int> atoms;
    for (Codes::InnerIterator it(codes, c); it; ++it) atoms.push_back(static_cast<int>(it.row()));
    ASSERT_EQ(atoms.size(), 3u);
    Eigen::MatrixXd z(16, 3);
    for (int i = 0; i < 3; ++i)
      z.col(i) = (dictionary->atoms.col(atoms[i]) - x.col(c)).cast<double>();
    Eigen::MatrixXd cov = z.transpose() * z;
    cov += Eigen::MatrixXd::Identity(3, 3) * ridge * cov.trace();
    Eigen::VectorXd w = cov.inverse() * Eigen::VectorXd::Ones(3);
    w /= w.sum();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(codes.coeff(atoms[i], c), w[i], 1e-4);
  }
}

TEST(LlcCoder, ZeroDescriptorGetsZeroCode) {
  Eigen::MatrixXf x = testing::random_descriptors(8, 2, 1);
  x.col(0).setZero();
  const Codes codes =
      make_coder(CoderOptions{.type = CoderType::llc}, testing::unit_dictionary(8, 20, 2))
          ->encode(x);
  EXPECT_EQ(testing::dense_column(codes, 0).squaredNorm(), 0.0f);
  EXPECT_EQ(codes.nonZeros(), 5);
}

}  // namespace
}  // namespace icub::recognition
