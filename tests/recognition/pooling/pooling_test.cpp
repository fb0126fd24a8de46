// Spatial-pyramid max/average pooling on hand-made codes (paper eq. 6).
#include "recognition/pooling.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/option_table.hpp"

namespace {

using namespace icub::recognition;

// A 100 × 100 image with descriptors at the given centres and K = 3 codes (dense columns).
EncodedImage make_encoded(const std::vector<std::pair<float, float>>& centres,
                          const std::vector<std::vector<float>>& codes) {
  EncodedImage e;
  e.image_width = 100;
  e.image_height = 100;
  Eigen::MatrixXf dense(3, static_cast<Eigen::Index>(codes.size()));
  for (std::size_t i = 0; i < codes.size(); ++i)
    for (int j = 0; j < 3; ++j) dense(j, static_cast<Eigen::Index>(i)) = codes[i][j];
  e.codes = dense.sparseView();
  for (const auto& [x, y] : centres) {
    Keypoint k;
    k.x = x;
    k.y = y;
    k.patch_size = 16;
    e.keypoints.push_back(k);
  }
  return e;
}

TEST(Pooling, LevelsGiveOnePlusFourPlusSixteenCells) {
  PoolingOptions options;
  EXPECT_EQ(options.cell_count(), 21);
  EXPECT_EQ(make_pooler(options)->output_dimension(1024), 1024 * 21);
}

TEST(Pooling, CustomVocLayoutHasEightCells) {
  PoolingOptions options;
  options.grids = {{1, 1}, {2, 2}, {3, 1}};
  EXPECT_EQ(options.cell_count(), 8);
  auto pooler = make_pooler(options);
  EXPECT_EQ(pooler->output_dimension(10), 80);
  const auto z = pooler->pool(make_encoded({{10, 10}}, {{1, 0, 0}}));
  EXPECT_EQ(z.size(), 3 * 8);
}

TEST(Pooling, CellIndexFollowsTheCentrePosition) {
  const PyramidGrid two{2, 2};
  EXPECT_EQ(pyramid_cell(two, 10, 10, 100, 100), 0);
  EXPECT_EQ(pyramid_cell(two, 60, 10, 100, 100), 1);
  EXPECT_EQ(pyramid_cell(two, 10, 60, 100, 100), 2);
  EXPECT_EQ(pyramid_cell(two, 100, 100, 100, 100), 3);  // the far edge belongs to the last cell
  const PyramidGrid bands{3, 1};
  EXPECT_EQ(pyramid_cell(bands, 50, 90, 100, 100), 1);
}

TEST(Pooling, MaxPerCellWithEmptyCellsZero) {
  PoolingOptions options;
  options.levels = {0, 1};  // cells: [whole] [TL TR BL BR]
  auto pooler = make_pooler(options);
  // Two descriptors in the top-left cell, one in the bottom-right; TR and BL are empty.
  const auto e = make_encoded({{10, 10}, {20, 30}, {80, 90}},
                              {{0.5f, 0.0f, 0.2f}, {0.1f, 0.7f, 0.0f}, {0.0f, 0.0f, 0.9f}});
  const Representation z = pooler->pool(e);
  ASSERT_EQ(z.size(), 15);
  const Eigen::Vector3f whole(0.5f, 0.7f, 0.9f), top_left(0.5f, 0.7f, 0.2f),
      bottom_right(0.0f, 0.0f, 0.9f);
  EXPECT_TRUE(z.segment(0, 3).isApprox(whole));
  EXPECT_TRUE(z.segment(3, 3).isApprox(top_left));
  EXPECT_TRUE(z.segment(6, 3).isZero());  // top-right: empty
  EXPECT_TRUE(z.segment(9, 3).isZero());  // bottom-left: empty
  EXPECT_TRUE(z.segment(12, 3).isApprox(bottom_right));
}

TEST(Pooling, MaxCountsImplicitZerosForNegativeCodes) {
  PoolingOptions options;
  options.levels = {0};
  auto pooler = make_pooler(options);
  // Atom 0: both negative → max is the larger negative; atom 1: one negative, one absent → 0.
  const auto z =
      pooler->pool(make_encoded({{10, 10}, {90, 90}}, {{-0.5f, -0.3f, 0}, {-0.2f, 0, 0}}));
  EXPECT_FLOAT_EQ(z[0], -0.2f);
  EXPECT_FLOAT_EQ(z[1], 0.0f);
  EXPECT_FLOAT_EQ(z[2], 0.0f);
}

TEST(Pooling, AverageDividesByTheCellMembers) {
  PoolingOptions options;
  options.type = PoolingType::avg;
  options.levels = {0, 1};
  auto pooler = make_pooler(options);
  const auto e = make_encoded({{10, 10}, {20, 30}, {80, 90}},
                              {{0.5f, 0.0f, 0.2f}, {0.1f, 0.7f, 0.0f}, {0.0f, 0.0f, 0.9f}});
  const Representation z = pooler->pool(e);
  EXPECT_TRUE(z.segment(0, 3).isApprox(Eigen::Vector3f(0.6f / 3, 0.7f / 3, 1.1f / 3)));
  EXPECT_TRUE(z.segment(3, 3).isApprox(Eigen::Vector3f(0.3f, 0.35f, 0.1f)));
  EXPECT_TRUE(z.segment(6, 6).isZero());
  EXPECT_TRUE(z.segment(12, 3).isApprox(Eigen::Vector3f(0, 0, 0.9f)));
}

TEST(Pooling, AnImageWithoutDescriptorsPoolsToZero) {
  auto pooler = make_pooler(PoolingOptions{});
  EncodedImage e;
  e.codes.resize(4, 0);
  e.image_width = e.image_height = 50;
  const auto z = pooler->pool(e);
  EXPECT_EQ(z.size(), 4 * 21);
  EXPECT_TRUE(z.isZero());
}

TEST(Pooling, UnknownNameAndBadLevelsNameTheField) {
  PoolingOptions bad;
  try {
    PoolingOptions::table().set(bad, "pooling.type", "median");
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field().value_or(""), "pooling.type");
    EXPECT_NE(std::string(e.what()).find("median"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("max, avg, mwl, mlcw or mlcw-fsr"), std::string::npos);
  }
  PoolingOptions negative;
  negative.levels = {0, -1};
  try {
    negative.check();
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field().value_or(""), "pooling.levels");
  }
}

TEST(Pooling, EveryTypeRoundTripsAndBuildsThePoolerOfItsName) {
  for (const PoolingType type : kPoolingTypeNames.values()) {
    EXPECT_EQ(kPoolingTypeNames.parse(to_string(type)), type);
    PoolingOptions options;
    options.type = type;
    EXPECT_EQ(make_pooler(options)->name(), to_string(type));
  }
  for (const PoolingCombine combine : kPoolingCombineNames.values())
    EXPECT_EQ(kPoolingCombineNames.parse(to_string(combine)), combine);
  EXPECT_EQ(kPoolingTypeNames.names(),
            (std::vector<std::string>{"max", "avg", "mwl", "mlcw", "mlcw-fsr"}));
}

}  // namespace
