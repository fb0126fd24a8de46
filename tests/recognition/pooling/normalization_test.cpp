// Power normalisation (eq. 16) and l2 on known values.
#include "recognition/normalization.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace {

using namespace icub::recognition;

TEST(Normalization, PowerKeepsTheSignAndRootsTheMagnitude) {
  Representation z(4);
  z << 4.0f, -9.0f, 0.0f, 0.25f;
  power_normalize(z, 0.5f);
  EXPECT_FLOAT_EQ(z[0], 2.0f);
  EXPECT_FLOAT_EQ(z[1], -3.0f);
  EXPECT_FLOAT_EQ(z[2], 0.0f);
  EXPECT_FLOAT_EQ(z[3], 0.5f);
}

TEST(Normalization, PowerOneIsTheIdentity) {
  Representation z(3);
  z << 0.3f, -2.0f, 7.0f;
  const Representation before = z;
  power_normalize(z, 1.0f);
  EXPECT_EQ(z, before);
}

TEST(Normalization, L2GivesUnitNormAndLeavesZeroAlone) {
  Representation z(2);
  z << 3.0f, -4.0f;
  l2_normalize(z);
  EXPECT_FLOAT_EQ(z[0], 0.6f);
  EXPECT_FLOAT_EQ(z[1], -0.8f);
  Representation zero = Representation::Zero(5);
  l2_normalize(zero);
  EXPECT_TRUE(zero.isZero());
}

TEST(Normalization, PowerThenGlobalL2) {
  Representation z(2);
  z << 9.0f, 16.0f;  // √ → 3, 4 → l2 → 0.6, 0.8
  normalize(z, NormalizationOptions{.power = 0.5f, .l2 = true});
  EXPECT_NEAR(z[0], 0.6f, 1e-6);
  EXPECT_NEAR(z[1], 0.8f, 1e-6);
}

TEST(Normalization, ExponentOutsideZeroOneNamesTheField) {
  try {
    NormalizationOptions{.power = 1.5f}.check();
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field().value_or(""), "normalization.power");
  }
}

}  // namespace
