// BCE coder (eq. 7, linear kernel): exact mode picks the true top-k dot products with value = the
// dot product; approximate (kd-forest) mode agrees with exact on well-separated atoms, is exact
// when its budget covers the dictionary, and finds more true neighbours with a larger budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>
#include <thread>

#include "recognition/coder.hpp"
#include "recognition/coding/coder_test_support.hpp"

namespace icub::recognition {
namespace {

std::vector<int> true_top_k(const Eigen::MatrixXf& atoms, const Eigen::VectorXf& x, int k) {
  const Eigen::VectorXf products = atoms.transpose() * x;
  std::vector<int> order(products.size());
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + k, order.end(),
                    [&](int a, int b) { return products[a] > products[b]; });
  order.resize(k);
  std::sort(order.begin(), order.end());
  return order;
}

std::vector<int> support(const Codes& codes, int column) {
  std::vector<int> rows;
  for (Codes::InnerIterator it(codes, column); it; ++it) rows.push_back(static_cast<int>(it.row()));
  return rows;
}

TEST(BceCoder, ExactPicksTheTopKWithDotProductValues) {
  auto dictionary = std::make_shared<Dictionary>();
  dictionary->atoms = Eigen::MatrixXf::Random(128, 300);  // signed atoms: negative products too
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(128, 400);
  const auto coder = make_coder(CoderOptions{.type = CoderType::bce}, dictionary);
  EXPECT_EQ(coder->name(), "bce");
  const Codes codes = coder->encode(x);
  for (int c = 0; c < x.cols(); ++c) {
    EXPECT_EQ(support(codes, c), true_top_k(dictionary->atoms, x.col(c), 5)) << "descriptor " << c;
    for (Codes::InnerIterator it(codes, c); it; ++it)
      EXPECT_NEAR(it.value(), dictionary->atoms.col(it.row()).dot(x.col(c)), 1e-3f);
  }
}

TEST(BceCoder, ValuesAreNotClipped) {
  auto dictionary = std::make_shared<Dictionary>();
  dictionary->atoms = -Eigen::MatrixXf::Identity(4, 6);  // every product with x ≥ 0 is ≤ 0
  Eigen::MatrixXf x = Eigen::MatrixXf::Zero(4, 1);
  x << 0.5f, 1.0f, 2.0f, 4.0f;
  const Codes codes =
      make_coder(CoderOptions{.type = CoderType::bce, .neighbours = 4}, dictionary)->encode(x);
  EXPECT_FLOAT_EQ(codes.coeff(0, 0), -0.5f);
  EXPECT_FLOAT_EQ(codes.coeff(1, 0), -1.0f);
  // Top 4: the zero atoms 4 and 5 (product exactly 0, so not stored), then atoms 0 and 1.
  EXPECT_EQ(codes.nonZeros(), 2);
}

TEST(BceCoder, ZeroDescriptorGetsZeroCodeInBothModes) {
  Eigen::MatrixXf x = testing::random_descriptors(16, 3, 1);
  x.col(1).setZero();
  for (const bool approximate : {false, true}) {
    const Codes codes =
        make_coder(CoderOptions{.type = approximate ? CoderType::bce_ann : CoderType::bce},
                   testing::unit_dictionary(16, 50, 2))
            ->encode(x);
    EXPECT_EQ(testing::dense_column(codes, 1).squaredNorm(), 0.0f);
    EXPECT_EQ(codes.nonZeros(), 10);
  }
}

TEST(BceCoder, ApproximateAgreesWithExactOnWellSeparatedAtoms) {
  const auto dictionary =
      testing::unit_dictionary(128, 1024, 3);  // unit norm: L2-nearest = top dot
  // Queries near a few atoms each, so that the top-5 atoms are well separated from the rest.
  std::mt19937 generator(4);
  std::uniform_int_distribution<int> atom(0, 1023);
  Eigen::MatrixXf x(128, 300);
  for (int c = 0; c < x.cols(); ++c) {
    x.col(c).setZero();
    for (int i = 0; i < 5; ++i)
      x.col(c) += (1.0f - 0.1f * i) * dictionary->atoms.col(atom(generator));
    x.col(c).normalize();
  }
  const Codes exact = make_coder(CoderOptions{.type = CoderType::bce}, dictionary)->encode(x);
  const auto approximate = make_coder(CoderOptions{.type = CoderType::bce_ann}, dictionary);
  EXPECT_EQ(approximate->name(), "bce-ann");
  const Codes codes = approximate->encode(x);
  int agree = 0;
  for (int c = 0; c < x.cols(); ++c) {
    const auto a = support(exact, c);
    const auto b = support(codes, c);
    std::vector<int> common;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    agree += static_cast<int>(common.size());
    for (Codes::InnerIterator it(codes, c); it; ++it)
      EXPECT_NEAR(it.value(), dictionary->atoms.col(it.row()).dot(x.col(c)), 1e-4f);
  }
  EXPECT_GT(agree, 0.8 * 5 * x.cols()) << agree << " of " << 5 * x.cols() << " entries agree";
}

// With a budget c ≥ K every leaf is visited: the kd-forest returns the exact L2 top k, which for
// unit-norm atoms is the exact top k of dot products, in every tree configuration.
TEST(BceCoder, ApproximateWithTheWholeDictionaryAsBudgetIsExact) {
  const auto dictionary = testing::unit_dictionary(32, 300, 11);
  const Eigen::MatrixXf x = testing::random_descriptors(32, 200, 12);
  for (const int trees : {1, 4}) {
    const auto approximate = make_coder(
        CoderOptions{.type = CoderType::bce_ann, .bce_comparisons = 300, .bce_trees = trees},
        dictionary);
    const Codes codes = approximate->encode(x);
    for (int c = 0; c < x.cols(); ++c) {
      EXPECT_EQ(support(codes, c), true_top_k(dictionary->atoms, x.col(c), 5))
          << trees << " trees, descriptor " << c;
      for (Codes::InnerIterator it(codes, c); it; ++it)
        EXPECT_NEAR(it.value(), dictionary->atoms.col(it.row()).dot(x.col(c)), 1e-5f);
    }
  }
}

// With a small budget (c = K/8) the forest still finds most of the true neighbours of
// descriptors that lie near atoms; more comparisons find more.
TEST(BceCoder, ApproximateRecallGrowsWithTheBudget) {
  const auto dictionary = testing::unit_dictionary(64, 1024, 13);
  std::mt19937 generator(14);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  Eigen::MatrixXf x(64, 300);
  for (int c = 0; c < x.cols(); ++c) {
    x.col(c) = dictionary->atoms.col((c * 37) % 1024);
    for (int r = 0; r < x.rows(); ++r) x(r, c) += noise(generator);
  }
  x.colwise().normalize();
  const auto recall = [&](int comparisons) {
    const Codes codes =
        make_coder(CoderOptions{.type = CoderType::bce_ann, .bce_comparisons = comparisons},
                   dictionary)
            ->encode(x);
    int found = 0;
    for (int c = 0; c < x.cols(); ++c) {
      const std::vector<int> truth = true_top_k(dictionary->atoms, x.col(c), 5);
      for (const int atom : support(codes, c))
        found += std::binary_search(truth.begin(), truth.end(), atom) ? 1 : 0;
    }
    return static_cast<double>(found) / (5.0 * x.cols());
  };
  const double small = recall(128), large = recall(512);
  std::printf("recall@5: c = 128 %.3f, c = 512 %.3f\n", small, large);
  EXPECT_GT(small, 0.3);
  EXPECT_GT(large, small);
}

TEST(BceCoder, ExactIsThreadSafe) {
  const auto dictionary = testing::unit_dictionary(128, 512, 7);
  const Eigen::MatrixXf x = testing::random_descriptors(128, 700, 8);
  const auto coder = make_coder(CoderOptions{.type = CoderType::bce}, dictionary);
  const Eigen::MatrixXf reference(coder->encode(x));
  std::vector<Eigen::MatrixXf> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 5; ++repeat) results[t] = Eigen::MatrixXf(coder->encode(x));
    });
  for (auto& thread : threads) thread.join();
  for (const auto& r : results) EXPECT_EQ(r, reference);
}

TEST(BceCoder, ApproximateIsDeterministicAndThreadSafe) {
  const auto dictionary = testing::unit_dictionary(32, 200, 5);
  const Eigen::MatrixXf x = testing::random_descriptors(32, 500, 6);
  const auto coder = make_coder(CoderOptions{.type = CoderType::bce_ann}, dictionary);
  const Eigen::MatrixXf reference(coder->encode(x));
  std::vector<Eigen::MatrixXf> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] { results[t] = Eigen::MatrixXf(coder->encode(x)); });
  for (auto& thread : threads) thread.join();
  for (const auto& r : results) EXPECT_EQ(r, reference);
  // A second coder on the same dictionary builds the same forest.
  const auto again = make_coder(CoderOptions{.type = CoderType::bce_ann}, dictionary);
  EXPECT_EQ(Eigen::MatrixXf(again->encode(x)), reference);
}

}  // namespace
}  // namespace icub::recognition
