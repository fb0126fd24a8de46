// VQ coder (eq. 3): a single 1 at the nearest atom; zero descriptors get zero codes.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "recognition/coder.hpp"
#include "recognition/coding/coder_test_support.hpp"

namespace icub::recognition {
namespace {

TEST(VqCoder, OneAtTheNearestAtom) {
  auto dictionary = std::make_shared<Dictionary>();
  dictionary->atoms = Eigen::MatrixXf::Random(16, 50) * 2.0f;  // atoms of varied norms
  const Eigen::MatrixXf x = testing::random_descriptors(16, 300, 4);
  const auto coder = make_coder(CoderOptions{.type = CoderType::vq}, dictionary);
  EXPECT_EQ(coder->name(), "vq");
  const Codes codes = coder->encode(x);
  ASSERT_EQ(codes.rows(), 50);
  ASSERT_EQ(codes.cols(), 300);
  for (int c = 0; c < x.cols(); ++c) {
    Eigen::Index nearest = 0;
    (dictionary->atoms.colwise() - x.col(c)).colwise().squaredNorm().minCoeff(&nearest);
    const Eigen::VectorXf u = testing::dense_column(codes, c);
    EXPECT_EQ(u.sum(), 1.0f);
    EXPECT_EQ(u[nearest], 1.0f) << "descriptor " << c;
  }
  EXPECT_EQ(codes.nonZeros(), 300);
}

TEST(VqCoder, ZeroDescriptorGetsZeroCode) {
  const auto coder =
      make_coder(CoderOptions{.type = CoderType::vq}, testing::unit_dictionary(8, 10, 1));
  Eigen::MatrixXf x = testing::random_descriptors(8, 3, 2);
  x.col(1).setZero();
  const Codes codes = coder->encode(x);
  EXPECT_EQ(testing::dense_column(codes, 1).squaredNorm(), 0.0f);
  EXPECT_EQ(codes.nonZeros(), 2);
}

TEST(CoderRegistry, NamesAndErrors) {
  EXPECT_EQ(parse_coder_type("llc"), CoderType::llc);
  EXPECT_EQ(to_string(CoderType::sc), "sc");
  for (const auto type : {CoderType::vq, CoderType::sc, CoderType::llc, CoderType::bce})
    EXPECT_EQ(parse_coder_type(to_string(type)), type);
  try {
    parse_coder_type("fisher");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
    EXPECT_NE(std::string(e.what()).find("fisher"), std::string::npos);
  }
  CoderOptions options;
  options.neighbours = 0;
  EXPECT_THROW(options.check(), Error);
  options = {};
  options.neighbours = 11;  // more neighbours than atoms
  EXPECT_THROW(make_coder(options, testing::unit_dictionary(4, 10, 1)), Error);
  EXPECT_THROW(make_coder(CoderOptions{}, nullptr), Error);
}

}  // namespace
}  // namespace icub::recognition
