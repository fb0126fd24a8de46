#include "common/error.hpp"

#include <gtest/gtest.h>

namespace {

TEST(Error, RendersFileLineAndField) {
  icub::Error error("must be positive");
  error.file("scene.yaml").line(12).field("table.height");
  EXPECT_STREQ(error.what(), "scene.yaml:12: table.height: must be positive");
  EXPECT_EQ(error.kind(), icub::Error::Kind::failure);
}

TEST(Error, UsageErrorNamesTheField) {
  const icub::Error error = icub::usage_error("must be one of vq, sc, llc, bce", "--coder");
  EXPECT_STREQ(error.what(), "--coder: must be one of vq, sc, llc, bce");
  EXPECT_EQ(error.kind(), icub::Error::Kind::bad_usage);
}

}  // namespace
