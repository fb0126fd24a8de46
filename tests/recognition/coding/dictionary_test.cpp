// Dictionary: k-means recovers planted clusters, random dictionaries sample the data, and the
// file format round-trips and refuses bad files.
#include "recognition/dictionary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace icub::recognition {
namespace {

// `clusters` well-separated centres in R^dimension, `per_cluster` noisy points around each.
struct Planted {
  Eigen::MatrixXf centres;
  Eigen::MatrixXf points;
};

Planted planted(int clusters, int dimension, int per_cluster, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  Planted p;
  p.centres = Eigen::MatrixXf::Zero(dimension, clusters);
  for (int c = 0; c < clusters; ++c) p.centres(c % dimension, c) = 1.0f + c / dimension;
  p.points.resize(dimension, clusters * per_cluster);
  for (int i = 0; i < p.points.cols(); ++i)
    for (int r = 0; r < dimension; ++r)
      p.points(r, i) = p.centres(r, i % clusters) + noise(generator);
  return p;
}

// Largest distance from a true centre to its nearest learned atom.
float worst_match(const Eigen::MatrixXf& centres, const Eigen::MatrixXf& atoms) {
  float worst = 0;
  for (int c = 0; c < centres.cols(); ++c)
    worst = std::max(worst, (atoms.colwise() - centres.col(c)).colwise().norm().minCoeff());
  return worst;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("icub-dict-test-" + name)).string();
}

// Whether a temporary of an atomic write of `path` (".<name>.tmp-…" beside it) is left behind.
bool temporary_left_beside(const std::filesystem::path& path) {
  const std::string prefix = "." + path.filename().string() + ".tmp";
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
    if (entry.path().filename().string().starts_with(prefix)) return true;
  return false;
}

TEST(Dictionary, KmeansElkanRecoversPlantedClusters) {
  const Planted p = planted(8, 16, 60, 3);
  DictionaryOptions options;
  options.size = 8;
  options.seed = 11;
  const Dictionary d = learn_dictionary(p.points, options);
  ASSERT_EQ(d.size(), 8);
  ASSERT_EQ(d.dimension(), 16);
  EXPECT_LT(worst_match(p.centres, d.atoms), 0.02f);
  // Seeded: the same options give the same atoms.
  EXPECT_EQ(learn_dictionary(p.points, options).atoms, d.atoms);
}

TEST(Dictionary, KmeansAnnRecoversPlantedClusters) {
  const Planted p = planted(6, 12, 50, 5);
  DictionaryOptions options;
  options.size = 6;
  options.algorithm = DictionaryOptions::KmeansAlgorithm::ann;
  EXPECT_LT(worst_match(p.centres, learn_dictionary(p.points, options).atoms), 0.02f);
}

TEST(Dictionary, SampleCapStillFindsClusters) {
  const Planted p = planted(4, 8, 500, 9);
  DictionaryOptions options;
  options.size = 4;
  options.max_samples = 100;
  EXPECT_LT(worst_match(p.centres, learn_dictionary(p.points, options).atoms), 0.03f);
}

TEST(Dictionary, RandomDictionaryIsDistinctNonZeroDataColumns) {
  Eigen::MatrixXf data = Eigen::MatrixXf::Random(5, 40);
  for (int i = 0; i < 40; i += 2) data.col(i).setZero();  // low-contrast patches
  DictionaryOptions options;
  options.method = DictionaryOptions::Method::random;
  options.size = 20;
  const Dictionary d = learn_dictionary(data, options);
  ASSERT_EQ(d.size(), 20);
  std::vector<int> used;
  for (int a = 0; a < d.size(); ++a) {
    int found = -1;
    for (int i = 0; i < data.cols(); ++i)
      if (data.col(i) == d.atoms.col(a)) found = i;
    ASSERT_GE(found, 0);
    EXPECT_EQ(found % 2, 1) << "a zero descriptor was sampled";
    used.push_back(found);
  }
  std::sort(used.begin(), used.end());
  EXPECT_EQ(std::unique(used.begin(), used.end()), used.end());
  options.size = 21;  // only 20 usable descriptors
  EXPECT_THROW(learn_dictionary(data, options), Error);
}

TEST(Dictionary, OptionsCheckNamesTheField) {
  DictionaryOptions options;
  options.size = 0;
  try {
    options.check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "dictionary.size");
  }
}

TEST(Dictionary, SaveLoadRoundTrip) {
  Dictionary d;
  d.atoms = Eigen::MatrixXf::Random(128, 33);
  const std::string path = temp_path("roundtrip.bin");
  d.save(path);
  EXPECT_FALSE(temporary_left_beside(path));
  const Dictionary e = Dictionary::load(path);
  EXPECT_EQ(e.atoms, d.atoms);
  std::filesystem::remove(path);
}

void expect_load_error(const std::string& path, const std::string& fragment) {
  try {
    Dictionary::load(path);
    FAIL() << "no error for " << fragment;
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), path);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(Dictionary, BadFilesAreErrorsNamingTheFile) {
  Dictionary d;
  d.atoms = Eigen::MatrixXf::Random(8, 4);
  const std::string good = temp_path("good.bin");
  const std::string bad = temp_path("bad.bin");
  d.save(good);
  const std::string bytes = bytes_of(good);

  expect_load_error(temp_path("missing.bin"), "cannot open");

  std::string wrong_version = bytes;
  wrong_version[8] = 7;
  write_bytes(bad, wrong_version);
  expect_load_error(bad, "version 7");

  write_bytes(bad, bytes.substr(0, bytes.size() - 5));
  expect_load_error(bad, "truncated");

  write_bytes(bad, bytes.substr(0, 10));
  expect_load_error(bad, "truncated");

  std::string corrupt = bytes;
  corrupt[30] ^= 0x40;
  write_bytes(bad, corrupt);
  expect_load_error(bad, "checksum");

  write_bytes(bad, "NOTADICT" + bytes.substr(8));
  expect_load_error(bad, "magic");

  write_bytes(bad, bytes + "x");
  expect_load_error(bad, "trailing");

  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(Dictionary, SaveToMissingDirectoryIsAnError) {
  Dictionary d;
  d.atoms = Eigen::MatrixXf::Random(4, 2);
  EXPECT_THROW(d.save("/nonexistent-dir-icub/dict.bin"), Error);
}

// Grey noise images, the left half flat (its patches give zero descriptors).
std::vector<cv::Mat> noise_images(int count, int seed) {
  cv::RNG random(static_cast<std::uint64_t>(seed));
  std::vector<cv::Mat> images;
  for (int i = 0; i < count; ++i) {
    cv::Mat image(48, 48, CV_8UC1);
    random.fill(image, cv::RNG::UNIFORM, 0, 256);
    image.colRange(0, 24).setTo(128);
    images.push_back(image);
  }
  return images;
}

Eigen::Index non_zero_columns(const Eigen::MatrixXf& values) {
  return (values.colwise().squaredNorm().array() > 0.0f).count();
}

TEST(LearnDictionary, SampleSpreadsMaxSamplesOverTheImages) {
  const std::vector<cv::Mat> images = noise_images(5, 7);
  const DenseSift sift(DenseSiftOptions{});
  DictionaryOptions options;
  options.size = 4;
  options.max_samples = 52;  // ⌈52 / 5⌉ = 11 per image
  Eigen::Index usable = 0;
  std::vector<Descriptors> described;
  for (const cv::Mat& image : images) {
    described.push_back(sift.compute(image));
    const Eigen::MatrixXf& values = described.back().values;
    ASSERT_GT(non_zero_columns(values), 11);
    ASSERT_LT(non_zero_columns(values), values.cols());  // the flat half gives zeros
    usable += non_zero_columns(values);
  }
  const Eigen::MatrixXf spread = sample_descriptors(images, sift, options);
  EXPECT_EQ(spread.cols(), 5 * 11);
  EXPECT_EQ(non_zero_columns(spread), spread.cols());
  const Eigen::MatrixXf all =
      sample_descriptors(images, sift, options, {.spread_over_images = false});
  EXPECT_EQ(all.cols(), usable);
  EXPECT_EQ(non_zero_columns(all), all.cols());
  // Descriptors computed beforehand give the same samples.
  EXPECT_EQ(sample_descriptors(described, options), spread);
  EXPECT_EQ(sample_descriptors(described, options, /*spread_over_images=*/false), all);

  // The same seed gives the same sample on any number of threads; another seed another one.
  EXPECT_EQ(sample_descriptors(images, sift, options, {.threads = 3}), spread);
  options.seed = 2;
  EXPECT_NE(sample_descriptors(images, sift, options), spread);
}

TEST(LearnDictionary, IsDeterministicForASeed) {
  const std::vector<cv::Mat> images = noise_images(4, 3);
  const DenseSift sift(DenseSiftOptions{});
  DictionaryOptions options;
  options.size = 6;
  options.max_samples = 200;
  options.max_iterations = 10;
  const Dictionary first = learn_dictionary(images, sift, options);
  EXPECT_EQ(first.size(), 6);
  EXPECT_EQ(first.dimension(), 128);
  EXPECT_EQ(learn_dictionary(images, sift, options).atoms, first.atoms);
  EXPECT_EQ(learn_dictionary(sample_descriptors(images, sift, options), options).atoms,
            first.atoms);
  options.seed = 9;
  EXPECT_NE(learn_dictionary(images, sift, options).atoms, first.atoms);
}

TEST(LearnDictionary, AnImageErrorNamesItsFile) {
  std::vector<cv::Mat> images = noise_images(2, 1);
  images.push_back(cv::Mat(8, 8, CV_8UC1, cv::Scalar(0)));  // smaller than one patch
  const std::vector<std::string> names = {"a.png", "b.png", "tiny.png"};
  try {
    sample_descriptors(images, DenseSift(DenseSiftOptions{}), DictionaryOptions{},
                       {.image_names = names});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), "tiny.png");
    EXPECT_NE(e.message().find("smaller than one 16-pixel patch"), std::string::npos)
        << e.message();
  }
  EXPECT_THROW(
      learn_dictionary(std::vector<cv::Mat>{}, DenseSift(DenseSiftOptions{}), DictionaryOptions{}),
      Error);
}

}  // namespace
}  // namespace icub::recognition
