// MWL pooling per (spatial cell, feature-space cluster) on hand-built codes (paper eq. 8).
#include "recognition/mwl_pooler.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "common/error.hpp"

namespace {

using namespace icub::recognition;

// Two planted 2-D clusters around (10, 0) and (0, 10).
Eigen::MatrixXf planted_sample(int per_cluster) {
  std::mt19937 random(7);
  std::normal_distribution<float> noise(0.0f, 0.3f);
  Eigen::MatrixXf sample(2, 2 * per_cluster);
  for (int i = 0; i < per_cluster; ++i) {
    sample.col(2 * i) << 10 + noise(random), noise(random);
    sample.col(2 * i + 1) << noise(random), 10 + noise(random);
  }
  return sample;
}

struct Image {
  EncodedImage encoded;
  Descriptors descriptors;
};

// A 100 × 100 image: descriptor i at centres[i] with 2-D value features[i] and dense code codes[i].
Image make_image(const std::vector<std::pair<float, float>>& centres,
                 const std::vector<Eigen::Vector2f>& features,
                 const std::vector<std::vector<float>>& codes) {
  Image image;
  const int K = static_cast<int>(codes.front().size());
  Eigen::MatrixXf dense(K, static_cast<Eigen::Index>(codes.size()));
  image.descriptors.values.resize(2, static_cast<Eigen::Index>(codes.size()));
  for (std::size_t i = 0; i < codes.size(); ++i) {
    for (int j = 0; j < K; ++j) dense(j, static_cast<Eigen::Index>(i)) = codes[i][j];
    image.descriptors.values.col(static_cast<Eigen::Index>(i)) = features[i];
    Keypoint k;
    k.x = centres[i].first;
    k.y = centres[i].second;
    k.patch_size = 16;
    image.encoded.keypoints.push_back(k);
  }
  image.encoded.codes = dense.sparseView();
  image.encoded.image_width = image.encoded.image_height = 100;
  image.descriptors.keypoints = image.encoded.keypoints;
  image.descriptors.image_width = image.descriptors.image_height = 100;
  return image;
}

MwlPooler fitted(PoolingOptions options) {
  options.type = PoolingType::mwl;
  MwlPooler pooler(options);
  const Eigen::MatrixXf sample = planted_sample(200);
  const std::vector<EncodedImage> none;
  const std::vector<int> labels;
  pooler.fit({none, labels, 1, sample});
  return pooler;
}

TEST(MwlPooler, SizeIsKTimesCellsTimesClusters) {
  PoolingOptions options;
  options.mwl_clusters = 2;
  const MwlPooler pooler = fitted(options);
  EXPECT_EQ(pooler.output_dimension(1024), 1024 * 21 * 2);
  EXPECT_EQ(pooler.representation_bytes(1024), 1024u * 21 * 2 * 4);
  EXPECT_EQ(pooler.centres().cols(), 2);
  // Paper defaults: K = 1024, S = 21, P = 16 → 344 064 entries (1.38 MB).
  PoolingOptions defaults;
  defaults.type = PoolingType::mwl;
  EXPECT_EQ(MwlPooler(defaults).output_dimension(1024), 344064);
}

TEST(MwlPooler, KmeansFindsThePlantedClusters) {
  PoolingOptions options;
  options.mwl_clusters = 2;
  const MwlPooler pooler = fitted(options);
  Eigen::MatrixXf probes(2, 2);
  probes << 9, 0.5, 0.5, 9;  // columns (9, 0.5) and (0.5, 9)
  const std::vector<int> cluster = pooler.assign(probes);
  EXPECT_NE(cluster[0], cluster[1]);
  EXPECT_NEAR(pooler.centres().col(cluster[0]).x(), 10.0f, 0.2f);
  EXPECT_NEAR(pooler.centres().col(cluster[1]).y(), 10.0f, 0.2f);
}

TEST(MwlPooler, PoolsPerCellAndCluster) {
  PoolingOptions options;
  options.mwl_clusters = 2;
  options.levels = {0, 1};  // cells: [whole] [TL TR BL BR]
  const MwlPooler pooler = fitted(options);
  Eigen::MatrixXf probes(2, 2);
  probes << 10, 0, 0, 10;
  const std::vector<int> c = pooler.assign(probes);  // c[0]: "A" cluster, c[1]: "B" cluster
  const Eigen::Vector2f A(10, 0), B(0, 10);
  // Three descriptors in the top-left cell (two A, one B), one B in the bottom-right. K = 3.
  const Image image = make_image({{10, 10}, {20, 20}, {30, 10}, {80, 80}}, {A, A, B, B},
                                 {{0.5f, 0, 0}, {0.2f, 0.7f, 0}, {0, 0, 0.9f}, {0.4f, 0, 0.3f}});
  const Representation z = pooler.pool(image.encoded, image.descriptors);
  ASSERT_EQ(z.size(), 3 * 5 * 2);
  const auto bin = [&](int cell, int cluster) {
    return Eigen::Vector3f(z.segment((cell * 2 + cluster) * 3, 3));
  };
  EXPECT_TRUE(bin(0, c[0]).isApprox(Eigen::Vector3f(0.5f, 0.7f, 0)));        // whole image, A
  EXPECT_TRUE(bin(0, c[1]).isApprox(Eigen::Vector3f(0.4f, 0, 0.9f)));        // whole image, B
  EXPECT_TRUE(bin(1, c[0]).isApprox(Eigen::Vector3f(0.5f, 0.7f, 0)));        // top-left, A
  EXPECT_TRUE(bin(1, c[1]).isApprox(Eigen::Vector3f(0, 0, 0.9f)));           // top-left, B
  EXPECT_TRUE(bin(4, c[1]).isApprox(Eigen::Vector3f(0.4f, 0, 0.3f)));        // bottom-right, B
  EXPECT_EQ(bin(4, c[0]).squaredNorm(), 0.0f);                               // empty bin
  EXPECT_EQ(bin(2, c[0]).squaredNorm() + bin(2, c[1]).squaredNorm(), 0.0f);  // empty cell
}

TEST(MwlPooler, OneClusterIsSpatialPyramidMaxPooling) {
  PoolingOptions options;
  options.mwl_clusters = 1;
  const MwlPooler pooler = fitted(options);
  std::mt19937 random(3);
  std::uniform_real_distribution<float> value(-1.0f, 1.0f), where(0.0f, 100.0f);
  std::vector<std::pair<float, float>> centres;
  std::vector<Eigen::Vector2f> features;
  std::vector<std::vector<float>> codes;
  for (int i = 0; i < 60; ++i) {
    centres.emplace_back(where(random), where(random));
    features.emplace_back(10, 0);
    std::vector<float> code(6, 0.0f);
    code[i % 6] = value(random);  // negative values too: the implicit-zero rule must agree
    code[(i * 7 + 1) % 6] = value(random);
    codes.push_back(code);
  }
  const Image image = make_image(centres, features, codes);
  PoolingOptions max_options;
  const Representation expected = make_pooler(max_options)->pool(image.encoded);
  const Representation z = pooler.pool(image.encoded, image.descriptors);
  ASSERT_EQ(z.size(), expected.size());
  EXPECT_TRUE(z.isApprox(expected));
}

TEST(MwlPooler, NeedsDescriptorsAndAFit) {
  PoolingOptions options;
  options.type = PoolingType::mwl;
  const auto pooler = make_pooler(options);
  EXPECT_EQ(pooler->name(), "mwl");
  EXPECT_TRUE(pooler->needs_fit());
  const Image image = make_image({{10, 10}}, {Eigen::Vector2f(10, 0)}, {{1, 0}});
  EXPECT_THROW(pooler->pool(image.encoded, image.descriptors), icub::Error);  // not fitted
  EXPECT_THROW(pooler->pool(image.encoded), icub::Error);                     // no descriptors
  PoolingOptions two;
  two.mwl_clusters = 2;
  const MwlPooler fitted_pooler = fitted(two);
  Image bad = image;
  bad.descriptors.values.resize(2, 2);
  EXPECT_THROW(fitted_pooler.pool(bad.encoded, bad.descriptors), icub::Error);
}

TEST(MwlPooler, BadClusterCountIsNamed) {
  PoolingOptions options;
  options.type = PoolingType::mwl;
  options.mwl_clusters = 0;
  try {
    options.check();
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.field().value_or(""), "pooling.mwl_clusters");
  }
}

TEST(MwlPooler, SaveLoadRoundTrip) {
  PoolingOptions options;
  options.mwl_clusters = 2;
  const MwlPooler pooler = fitted(options);
  const Image image = make_image({{10, 10}, {70, 30}}, {Eigen::Vector2f(10, 0), {0, 10}},
                                 {{0.3f, 0.1f}, {0, 0.8f}});
  const std::string path =
      (std::filesystem::temp_directory_path() / "icub_mwl_roundtrip.icubrec").string();
  ArchiveWriter out("pooler-test", 1);
  pooler.save(out, "pooler");
  out.write(path);
  options.type = PoolingType::mwl;
  MwlPooler again(options);
  again.load(ArchiveReader::read(path, "pooler-test", 1), "pooler");
  std::filesystem::remove(path);
  EXPECT_TRUE(again.pool(image.encoded, image.descriptors)
                  .isApprox(pooler.pool(image.encoded, image.descriptors)));
  PoolingOptions three = options;
  three.mwl_clusters = 3;
  MwlPooler mismatched(three);
  ArchiveWriter out2("pooler-test", 1);
  pooler.save(out2, "pooler");
  out2.write(path);
  EXPECT_THROW(mismatched.load(ArchiveReader::read(path, "pooler-test", 1), "pooler"), icub::Error);
  std::filesystem::remove(path);
}

}  // namespace
