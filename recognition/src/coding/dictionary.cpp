// Dictionary learning (VLFeat k-means or a random sample of the data) and its file format
// (see dictionary.hpp).
//
// File layout, little-endian:
//   "ICUBDICT" (8 bytes) | version u32 (= 1) | dimension u32 | size u32 |
//   atoms: dimension × size float32, column-major | FNV-1a 64-bit checksum of the atom bytes u64
#include "recognition/dictionary.hpp"

extern "C" {
#include <vl/kmeans.h>
#include <vl/random.h>
}

#include <algorithm>
#include <atomic>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <span>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/fnv1a.hpp"
#include "common/parallel_for.hpp"

namespace icub::recognition {
namespace {

constexpr char kMagic[8] = {'I', 'C', 'U', 'B', 'D', 'I', 'C', 'T'};
constexpr std::uint32_t kVersion = 1;

// Indices of the non-zero columns, a random subset of at most `cap` of them (seeded), in order.
std::vector<Eigen::Index> sample_usable(const Eigen::MatrixXf& descriptors, int cap,
                                        std::uint64_t seed) {
  std::vector<Eigen::Index> usable;
  usable.reserve(descriptors.cols());
  for (Eigen::Index j = 0; j < descriptors.cols(); ++j)
    if (!(descriptors.col(j).array() == 0.0f).all()) usable.push_back(j);
  if (static_cast<Eigen::Index>(usable.size()) > cap) {
    std::mt19937_64 generator(seed);
    for (int i = 0; i < cap; ++i) {  // partial Fisher–Yates
      std::uniform_int_distribution<size_t> pick(i, usable.size() - 1);
      std::swap(usable[i], usable[pick(generator)]);
    }
    usable.resize(cap);
  }
  return usable;
}

// The non-zero descriptors of one image, at most `quota` of them chosen with `seed`, in grid order.
Eigen::MatrixXf sample_columns(const Eigen::MatrixXf& values, std::size_t quota,
                               std::uint64_t seed) {
  std::vector<Eigen::Index> usable;
  for (Eigen::Index i = 0; i < values.cols(); ++i)
    if (values.col(i).squaredNorm() > 0.0f) usable.push_back(i);
  if (usable.size() > quota) {
    std::mt19937_64 random(seed);
    for (std::size_t i = usable.size(); i > 1; --i) std::swap(usable[i - 1], usable[random() % i]);
    usable.resize(quota);
    std::sort(usable.begin(), usable.end());
  }
  Eigen::MatrixXf sample(values.rows(), static_cast<Eigen::Index>(usable.size()));
  for (std::size_t i = 0; i < usable.size(); ++i) sample.col(i) = values.col(usable[i]);
  return sample;
}

// How many descriptors each of `n` images may give (n ≥ 1).
std::size_t per_image_quota(std::size_t n, int max_samples, bool spread) {
  if (!spread) return std::numeric_limits<std::size_t>::max();
  return (static_cast<std::size_t>(max_samples) + n - 1) / n;
}

// The per-image samples side by side, in image order.
Eigen::MatrixXf stack_columns(const std::vector<Eigen::MatrixXf>& samples) {
  Eigen::Index rows = 0, total = 0;
  for (const auto& s : samples) {
    rows = std::max(rows, s.rows());
    total += s.cols();
  }
  Eigen::MatrixXf stacked(rows, total);
  Eigen::Index at = 0;
  for (const auto& s : samples) {
    if (s.cols() == 0) continue;
    stacked.middleCols(at, s.cols()) = s;
    at += s.cols();
  }
  return stacked;
}

}  // namespace

Dictionary learn_dictionary(const Eigen::MatrixXf& descriptors, const DictionaryOptions& options) {
  options.check();
  const int wanted =
      options.method == DictionaryOptions::Method::random ? options.size : options.max_samples;
  std::vector<Eigen::Index> chosen = sample_usable(descriptors, wanted, options.seed);
  if (static_cast<int>(chosen.size()) < options.size)
    throw Error("only " + std::to_string(chosen.size()) +
                " usable (non-zero) descriptors for a dictionary of " +
                std::to_string(options.size) + " atoms")
        .field("descriptors");
  const int dimension = static_cast<int>(descriptors.rows());
  Eigen::MatrixXf samples(dimension, static_cast<Eigen::Index>(chosen.size()));
  for (size_t i = 0; i < chosen.size(); ++i) samples.col(i) = descriptors.col(chosen[i]);

  Dictionary dictionary;
  if (options.method == DictionaryOptions::Method::random) {
    dictionary.atoms = std::move(samples);
    return dictionary;
  }
  VlKMeans* kmeans = vl_kmeans_new(VL_TYPE_FLOAT, VlDistanceL2);
  if (kmeans == nullptr) throw Error("VLFeat could not allocate k-means");
  vl_kmeans_set_algorithm(kmeans, options.algorithm == DictionaryOptions::KmeansAlgorithm::elkan
                                      ? VlKMeansElkan
                                      : VlKMeansANN);
  vl_kmeans_set_initialization(kmeans, VlKMeansPlusPlus);
  vl_kmeans_set_max_num_iterations(kmeans, options.max_iterations);
  vl_kmeans_set_num_repetitions(kmeans, 1);
  vl_rand_seed(vl_get_rand(), static_cast<vl_uint32>(options.seed ^ (options.seed >> 32)));
  vl_kmeans_cluster(kmeans, samples.data(), dimension, samples.cols(), options.size);
  const auto* centers = static_cast<const float*>(vl_kmeans_get_centers(kmeans));
  dictionary.atoms = Eigen::Map<const Eigen::MatrixXf>(centers, dimension, options.size);
  vl_kmeans_delete(kmeans);
  return dictionary;
}

Eigen::MatrixXf sample_descriptors(const std::vector<cv::Mat>& images, const DenseSift& sift,
                                   const DictionaryOptions& options,
                                   const DescriptorSampling& sampling) {
  options.check();
  const std::size_t n = images.size();
  if (n == 0) throw Error("no images to learn a dictionary from").field("images");
  if (!sampling.image_names.empty() && sampling.image_names.size() != n)
    throw Error("one name per image is needed").field("DescriptorSampling.image_names");
  const std::size_t quota = per_image_quota(n, options.max_samples, sampling.spread_over_images);
  std::vector<Eigen::MatrixXf> samples(n);
  std::atomic<std::size_t> done{0};
  parallel_for(n, sampling.threads, [&](std::size_t i) {
    Descriptors described;
    try {
      described = sift.compute(images[i]);
    } catch (Error& e) {
      if (!sampling.image_names.empty()) e.file(sampling.image_names[i]);
      throw;
    }
    samples[i] = sample_columns(described.values, quota, options.seed * 1000003ULL + i);
    if (sampling.on_image_described) sampling.on_image_described(++done, n);
  });
  return stack_columns(samples);
}

Eigen::MatrixXf sample_descriptors(const std::vector<Descriptors>& described,
                                   const DictionaryOptions& options, bool spread_over_images) {
  options.check();
  return sample_descriptors(described, options.max_samples, options.seed, spread_over_images);
}

Eigen::MatrixXf sample_descriptors(const std::vector<Descriptors>& described, int max_samples,
                                   std::uint64_t seed, bool spread_over_images) {
  const std::size_t n = described.size();
  if (n == 0) throw Error("no images to learn a dictionary from").field("descriptors");
  if (max_samples < 1) throw usage_error("must be ≥ 1", "dictionary.max_samples");
  const std::size_t quota = per_image_quota(n, max_samples, spread_over_images);
  std::vector<Eigen::MatrixXf> samples(n);
  for (std::size_t i = 0; i < n; ++i)
    samples[i] = sample_columns(described[i].values, quota, seed * 1000003ULL + i);
  return stack_columns(samples);
}

Dictionary learn_dictionary(const std::vector<cv::Mat>& images, const DenseSift& sift,
                            const DictionaryOptions& options, const DescriptorSampling& sampling) {
  return learn_dictionary(sample_descriptors(images, sift, options, sampling), options);
}

void Dictionary::save(const std::string& path) const {
  const std::uint32_t header[3] = {kVersion, static_cast<std::uint32_t>(dimension()),
                                   static_cast<std::uint32_t>(size())};
  const size_t bytes = static_cast<size_t>(atoms.size()) * sizeof(float);
  const std::uint64_t checksum = fnv1a64(atoms.data(), bytes);
  const auto as_bytes = [](const void* data, size_t size) {
    return std::span(static_cast<const unsigned char*>(data), size);
  };
  try {
    AtomicFileWriter out(path);
    out.write(as_bytes(kMagic, sizeof kMagic));
    out.write(as_bytes(header, sizeof header));
    out.write(as_bytes(atoms.data(), bytes));
    out.write(as_bytes(&checksum, sizeof checksum));
    out.commit();
  } catch (const Error& e) {
    throw Error("cannot write the dictionary: " + e.message()).file(path);
  }
}

Dictionary Dictionary::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the dictionary file").file(path);
  char magic[sizeof kMagic];
  std::uint32_t header[3] = {0, 0, 0};
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw Error("not an icub-twin dictionary file (bad magic)").file(path);
  in.read(reinterpret_cast<char*>(header), sizeof header);
  if (!in) throw Error("truncated dictionary header").file(path);
  if (header[0] != kVersion)
    throw Error("unsupported dictionary version " + std::to_string(header[0]) + " (expected " +
                std::to_string(kVersion) + ")")
        .file(path);
  const std::uint64_t dimension = header[1];
  const std::uint64_t size = header[2];
  if (dimension == 0 || size == 0 || dimension * size > (1ull << 32))
    throw Error("implausible dictionary dimensions " + std::to_string(dimension) + "×" +
                std::to_string(size))
        .file(path);
  Dictionary dictionary;
  dictionary.atoms.resize(static_cast<Eigen::Index>(dimension), static_cast<Eigen::Index>(size));
  const size_t bytes = dimension * size * sizeof(float);
  in.read(reinterpret_cast<char*>(dictionary.atoms.data()), static_cast<std::streamsize>(bytes));
  std::uint64_t checksum = 0;
  in.read(reinterpret_cast<char*>(&checksum), sizeof checksum);
  if (!in) throw Error("truncated dictionary file").file(path);
  if (in.peek() != std::ifstream::traits_type::eof())
    throw Error("trailing bytes after the dictionary").file(path);
  if (checksum != fnv1a64(dictionary.atoms.data(), bytes))
    throw Error("dictionary checksum mismatch (corrupt file)").file(path);
  if (!dictionary.atoms.allFinite())
    throw Error("the dictionary holds non-finite numbers").file(path);
  return dictionary;
}

}  // namespace icub::recognition
