// The exact top-k search of exact BCE (recognition/src/atom_search/bounded_top_products.hpp) and
// its scan kernels (scan_kernels.hpp), at every instruction-set level this CPU supports: the k
// values found equal the brute-force k largest of Dᵀx (as values, so that ties may pick either
// atom), each found value is the found atom's dot product, and the kernels match plain loops — on
// random signed data, SIFT-like clustered data, ties, all-negative scores, zero descriptors,
// sizes that are not multiples of the tile and group widths, and real grocery-10 SIFT.
#include "atom_search/bounded_top_products.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "atom_search/scan_kernels.hpp"
#include "recognition/dense_sift.hpp"
#include "recognition/image.hpp"

namespace icub::recognition::detail {
namespace {

std::vector<ScanLevel> supported_levels() {
  std::vector<ScanLevel> levels{ScanLevel::baseline};
  if (best_scan_level() != ScanLevel::baseline) levels.push_back(ScanLevel::avx2);
  if (best_scan_level() >= ScanLevel::avx512) levels.push_back(ScanLevel::avx512);
  if (best_scan_level() == ScanLevel::avx512_bf16) levels.push_back(ScanLevel::avx512_bf16);
  return levels;
}

const char* name(ScanLevel level) {
  switch (level) {
    case ScanLevel::baseline:
      return "baseline";
    case ScanLevel::avx2:
      return "avx2";
    case ScanLevel::avx512:
      return "avx512";
    case ScanLevel::avx512_bf16:
      return "avx512_bf16";
  }
  return "?";
}

// Runs the bounded search at every level and checks each column against brute force.
void expect_exact_top_k(const Eigen::MatrixXf& atoms, const Eigen::MatrixXf& x, int k,
                        int rank = 32) {
  const Eigen::MatrixXf products = atoms.transpose() * x;
  for (const ScanLevel level : supported_levels()) {
    const BoundedTopProducts top(atoms, rank, level);
    int visited = 0;
    top.for_each_top_k(x, k, [&](int column, const TopK& best) {
      ASSERT_EQ(column, visited++) << name(level);
      if (x.col(column).squaredNorm() == 0.0f) {
        EXPECT_EQ(best.size(), 0) << name(level) << ": zero descriptor " << column;
        return;
      }
      std::vector<float> truth(products.col(column).data(),
                               products.col(column).data() + products.rows());
      std::partial_sort(truth.begin(), truth.begin() + k, truth.end(), std::greater<float>());
      ASSERT_EQ(best.size(), std::min<int>(k, static_cast<int>(atoms.cols())));
      std::vector<int> seen;
      for (int i = 0; i < best.size(); ++i) {
        EXPECT_NEAR(best.score(i), truth[static_cast<std::size_t>(i)], 1e-4f)
            << name(level) << ": column " << column << ", rank " << i;
        EXPECT_NEAR(best.score(i), products(best.index(i), column), 1e-4f);
        seen.push_back(best.index(i));
      }
      std::sort(seen.begin(), seen.end());
      EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end()) << "atom twice";
    });
    EXPECT_EQ(visited, x.cols());
  }
}

Eigen::MatrixXf uniform(int rows, int cols, unsigned seed, float low, float high) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<float> value(low, high);
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = value(generator);
  return m;
}

// Non-negative unit atoms around a few centres and descriptors near atoms (as SIFT and k-means
// atoms are): the bound prunes most atoms here, so the pruning itself is exercised.
std::pair<Eigen::MatrixXf, Eigen::MatrixXf> sift_like(int atoms, int columns, unsigned seed) {
  const Eigen::MatrixXf centres = uniform(128, 12, seed, 0.0f, 1.0f);
  std::mt19937 generator(seed + 1);
  std::normal_distribution<float> noise(0.0f, 0.08f);
  std::uniform_int_distribution<int> pick_centre(0, 11), pick_atom(0, atoms - 1);
  Eigen::MatrixXf d(128, atoms), x(128, columns);
  for (int a = 0; a < atoms; ++a)
    for (int r = 0; r < 128; ++r)
      d(r, a) = std::max(0.0f, centres(r, pick_centre(generator)) + 2.0f * noise(generator));
  d.colwise().normalize();
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < 128; ++r)
      x(r, c) = std::max(0.0f, d(r, pick_atom(generator)) + noise(generator));
  x.colwise().normalize();
  return {d, x};
}

TEST(BoundedTopProducts, RandomSignedDataAtOddSizes) {
  // K = 1031 (not a multiple of 16, an odd number of tiles), 263 columns (two 128-column
  // blocks and a tail that is not a multiple of the 4-column group).
  expect_exact_top_k(uniform(128, 1031, 1, -1.0f, 1.0f), uniform(128, 263, 2, -1.0f, 1.0f), 5);
  expect_exact_top_k(uniform(128, 40, 3, -1.0f, 1.0f), uniform(128, 9, 4, -1.0f, 1.0f), 7, 16);
}

TEST(BoundedTopProducts, SiftLikeDataWithZeroDescriptors) {
  auto [atoms, x] = sift_like(1024, 300, 5);
  x.col(0).setZero();
  x.col(131).setZero();
  x.col(299).setZero();
  expect_exact_top_k(atoms, x, 5);
  expect_exact_top_k(atoms, x, 5, 48);  // the exact BCE coder's rank
  expect_exact_top_k(atoms, x, 1);
  expect_exact_top_k(atoms, x, 40);  // k > 32: the seeds are the true projected top k
}

TEST(BoundedTopProducts, TiesBetweenDuplicatedAtoms) {
  auto [atoms, x] = sift_like(256, 60, 6);
  // Every atom four times (tied products, also across tiles and seed classes).
  Eigen::MatrixXf repeated(128, 4 * atoms.cols());
  for (int copy = 0; copy < 4; ++copy)
    repeated.middleCols(copy * atoms.cols(), atoms.cols()) = atoms;
  expect_exact_top_k(repeated, x, 5);
  // Descriptors equal to an atom: the top score is tied between its copies.
  expect_exact_top_k(repeated, atoms.leftCols(20), 6);
}

TEST(BoundedTopProducts, AllScoresNegative) {
  auto [atoms, x] = sift_like(500, 80, 7);
  expect_exact_top_k(-atoms, x, 5);  // every μᵀx ≤ 0: the top k are the least negative
}

// Atoms in a 32-dimensional subspace (no residual beyond the projection, so the bound is the
// projected score itself) in families of 16 near-copies whose products differ by about the bf16
// rounding of the projected scores. (Dropping the rounding allowance did not make this test
// fail; the allowance itself is checked against the kernel in EveryLevelMatchesPlainLoops.)
TEST(BoundedTopProducts, NearTiesWithinTheProjectionRounding) {
  const Eigen::MatrixXf span = uniform(128, 32, 11, -1.0f, 1.0f);
  const Eigen::MatrixXf families = uniform(32, 64, 12, -1.0f, 1.0f);
  const Eigen::MatrixXf wobble = uniform(32, 1024, 13, -3e-3f, 3e-3f);
  Eigen::MatrixXf coordinates(32, 1024);
  for (int a = 0; a < 1024; ++a) coordinates.col(a) = families.col(a / 16) + wobble.col(a);
  Eigen::MatrixXf atoms = span * coordinates;
  atoms.colwise().normalize();
  Eigen::MatrixXf x(128, 256);
  for (int c = 0; c < 256; ++c) x.col(c) = span * families.col(c % 64);
  x += 0.05f * uniform(128, 256, 14, -1.0f, 1.0f);
  x.colwise().normalize();
  expect_exact_top_k(atoms, x, 5);
}

TEST(BoundedTopProducts, RealSiftDescriptors) {
  const std::filesystem::path root =
      std::filesystem::path(ICUB_TWIN_SHARED_DIR) / "datasets/grocery-10/train";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "grocery-10 not found at " << root;
  const auto descriptors_of = [&](const char* class_name) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(root / class_name))
      files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    cv::Mat image;
    cv::resize(read_image(files.front().string()), image, cv::Size(160, 160));
    return DenseSift(DenseSiftOptions{}).compute(image).values;
  };
  // Atoms: every 3rd descriptor of a banana (720 atoms, as a sampled dictionary); descriptors of
  // an apple, with its low-contrast (zero) patches.
  const Eigen::MatrixXf banana = descriptors_of("banana");
  Eigen::MatrixXf atoms(128, banana.cols() / 3);
  for (Eigen::Index a = 0; a < atoms.cols(); ++a) atoms.col(a) = banana.col(3 * a);
  const Eigen::MatrixXf apple = descriptors_of("apple").leftCols(400);
  expect_exact_top_k(atoms, apple, 5);
  expect_exact_top_k(atoms, apple, 5, 48);
}

TEST(ScanKernels, Bfloat16RoundsToNearestEven) {
  EXPECT_EQ(from_bf16(to_bf16(1.0f)), 1.0f);
  EXPECT_EQ(from_bf16(to_bf16(-0.15625f)), -0.15625f);  // exactly representable
  // Spacing 1/128 above 1: nearest, and half-way cases to the even neighbour.
  EXPECT_EQ(from_bf16(to_bf16(1.0f + 3.0f / 512)), 1.0f + 1.0f / 128);
  EXPECT_EQ(from_bf16(to_bf16(1.0f + 1.0f / 256)), 1.0f);
  EXPECT_EQ(from_bf16(to_bf16(1.0f + 3.0f / 256)), 1.0f + 1.0f / 64);
  EXPECT_EQ(to_bf16(1e-39f), 0);  // sub-normal: flushed as the instructions do
  for (const float v : {0.3f, -0.7f, 1e-3f, 123.4f})
    EXPECT_LE(std::fabs(from_bf16(to_bf16(v)) - v), std::fabs(v) / 256) << v;
}

TEST(ScanKernels, EveryLevelMatchesPlainLoops) {
  constexpr int rank = 24, size = 71, tiles = (size + kTileWidth - 1) / kTileWidth;
  const Eigen::MatrixXf projected = uniform(rank, size, 8, -1.0f, 1.0f);
  const Eigen::MatrixXf y = uniform(rank, kGroupColumns, 9, -1.0f, 1.0f);
  const std::vector<float> packed = pack_tiles(projected.data(), rank, size);
  const Eigen::MatrixXf expected = projected.transpose() * y;
  const Eigen::VectorXf norms = uniform(size, 1, 10, 0.0f, 1.0f);
  for (const ScanLevel level : supported_levels()) {
    const ScanKernels& kernels = scan_kernels(level);
    std::vector<float> scores(static_cast<std::size_t>(kGroupColumns) * tiles * kTileWidth);
    kernels.tile_scores(packed.data(), tiles, rank, y.data(), scores.data());
    for (int g = 0; g < kGroupColumns; ++g)
      for (int a = 0; a < size; ++a)
        EXPECT_NEAR(scores[static_cast<std::size_t>(g * tiles * kTileWidth + a)], expected(a, g),
                    1e-5f)
            << name(level) << " column " << g << " atom " << a;
    if (kernels.tile_scores_bf16) {  // against the same products of the bf16-rounded inputs
      std::vector<float> bf16_scores(scores.size());
      std::vector<std::uint32_t> pairs;
      for (int g = 0; g < kGroupColumns; ++g)
        for (int p = 0; p < rank / 2; ++p) pairs.push_back(bf16_pair(y(2 * p, g), y(2 * p + 1, g)));
      kernels.tile_scores_bf16(pack_tiles_bf16(projected.data(), rank, size).data(), tiles, rank,
                               pairs.data(), bf16_scores.data());
      for (int g = 0; g < kGroupColumns; ++g)
        for (int a = 0; a < size; ++a) {
          double product = 0.0;
          for (int i = 0; i < rank; ++i)
            product += static_cast<double>(from_bf16(to_bf16(projected(i, a)))) *
                       from_bf16(to_bf16(y(i, g)));
          const double found = bf16_scores[static_cast<std::size_t>(g * tiles * kTileWidth + a)];
          EXPECT_NEAR(found, product, 1e-5)
              << name(level) << " bf16, column " << g << " atom " << a;
          // The allowance BoundedTopProducts adds: |aᵀy − ãᵀỹ| ≤ ||a − ã|| ||y|| + ||ã|| ||y − ỹ||.
          double a_error = 0, a_norm = 0, y_error = 0;
          for (int i = 0; i < rank; ++i) {
            const double ra = from_bf16(to_bf16(projected(i, a))), ry = from_bf16(to_bf16(y(i, g)));
            a_error += (projected(i, a) - ra) * (projected(i, a) - ra);
            a_norm += ra * ra;
            y_error += (y(i, g) - ry) * (y(i, g) - ry);
          }
          const double allowance = std::sqrt(a_error) * y.col(g).cast<double>().norm() +
                                   std::sqrt(a_norm) * std::sqrt(y_error);
          EXPECT_LE(std::fabs(found - expected(a, g)), allowance + 1e-5);
          EXPECT_GT(std::fabs(found - expected(a, g)), 0.0);  // the rounding is really there
        }
    }
    const float* column = scores.data();
    EXPECT_NEAR(kernels.dot(projected.col(3).data(), y.data(), rank), expected(3, 0), 1e-5f);
    std::vector<int> above(tiles * kTileWidth), truth;
    for (int a = 0; a < size; ++a)
      if (column[a] + norms[a] * 0.3f >= 0.2f) truth.push_back(a);
    const int count = kernels.indices_above(column, norms.data(), 0.3f, 0.2f, size, above.data());
    above.resize(static_cast<std::size_t>(count));
    EXPECT_EQ(above, truth) << name(level);
    // Seeds: k different atoms with their own scores, the best atom among them.
    TopK seeds(5);
    kernels.offer_seeds(seeds, column, size);
    ASSERT_EQ(seeds.size(), 5);
    EXPECT_EQ(seeds.score(0), *std::max_element(column, column + size)) << name(level);
    for (int i = 0; i < seeds.size(); ++i) EXPECT_EQ(seeds.score(i), column[seeds.index(i)]);
  }
}

}  // namespace
}  // namespace icub::recognition::detail
