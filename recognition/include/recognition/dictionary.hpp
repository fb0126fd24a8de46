// Dictionary — the K atoms D = [μ_1 … μ_K] ∈ R^{d×K} that coders express descriptors in
// (paper §3.1 eq. 1, §5.3).
//
// Learned by k-means (VLFeat, Elkan or ANN, k-means++ initialisation, seeded) on a random sample
// of at most `max_samples` training descriptors (paper: 1 M), or sampled at random from the data
// (§5.3 "random dictionary"). Zero descriptors (low-contrast patches) are never used.
//
//   Dictionary d = learn_dictionary(train_images, sift, DictionaryOptions{});
//   Dictionary d = learn_dictionary(descriptor_matrix, DictionaryOptions{});
//   d.save("dict.bin");  Dictionary e = Dictionary::load("dict.bin");
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "common/enum_names.hpp"
#include "recognition/dense_sift.hpp"

namespace icub {
template <typename Options>
class OptionTable;
}  // namespace icub

namespace icub::recognition {

struct DictionaryOptions {
  enum class Method { kmeans, random };
  enum class KmeansAlgorithm { elkan, ann };
  Method method = Method::kmeans;  // k-means, or atoms sampled at random from the descriptors
  int size = 1024;                 // K, number of atoms (paper §4: 1024 for iCubWorld)
  int max_samples = 1'000'000;     // cap on descriptors sampled for learning (paper: 1 M)
  KmeansAlgorithm algorithm = KmeansAlgorithm::elkan;
  int max_iterations = 100;
  std::uint64_t seed = 1;  // sampling and k-means++ initialisation
  void check() const;      // throws icub::Error naming the dotted field ("dictionary.size")
  static const OptionTable<DictionaryOptions>& table();  // "dictionary.size", ...
};

inline constexpr auto kDictionaryMethodNames = enum_names<DictionaryOptions::Method>(
    "dictionary method",
    {{DictionaryOptions::Method::kmeans, "kmeans"}, {DictionaryOptions::Method::random, "random"}});
inline constexpr auto kKmeansAlgorithmNames = enum_names<DictionaryOptions::KmeansAlgorithm>(
    "k-means algorithm", {{DictionaryOptions::KmeansAlgorithm::elkan, "elkan"},
                          {DictionaryOptions::KmeansAlgorithm::ann, "ann"}});
inline std::string to_string(DictionaryOptions::Method method) {
  return kDictionaryMethodNames.print(method);
}
inline std::string to_string(DictionaryOptions::KmeansAlgorithm algorithm) {
  return kKmeansAlgorithmNames.print(algorithm);
}

struct Dictionary {
  Eigen::MatrixXf atoms;  // d × K, one atom per column

  int size() const { return static_cast<int>(atoms.cols()); }
  int dimension() const { return static_cast<int>(atoms.rows()); }
  void save(const std::string& path) const;         // versioned binary; atomic write
  static Dictionary load(const std::string& path);  // throws icub::Error on a bad file
};

// `descriptors` is d × N (columns are samples). Throws icub::Error if there are fewer usable
// (non-zero) descriptors than atoms.
Dictionary learn_dictionary(const Eigen::MatrixXf& descriptors, const DictionaryOptions& options);

// How the images' descriptors are gathered before learn_dictionary draws its own sample of at
// most max_samples from them.
struct DescriptorSampling {
  // true: at most ⌈max_samples / n⌉ non-zero descriptors of each of the n images (a seeded
  // per-image choice, kept in grid order), so that every image is represented in the sample;
  // false: every non-zero descriptor of every image.
  bool spread_over_images = true;
  int threads = 1;  // images described in parallel (≤ 0: one per core); the sample is the same
  std::span<const std::string> image_names{};  // when given, an image's error names it as its file
  // Called after each image, from the thread that described it.
  std::function<void(std::size_t done, std::size_t total)> on_image_described{};
};

// Dense SIFT of each image, sampled as `sampling` says and stacked in image order: d × N.
// Throws icub::Error on no images or an image smaller than a patch.
Eigen::MatrixXf sample_descriptors(const std::vector<cv::Mat>& images, const DenseSift& sift,
                                   const DictionaryOptions& options,
                                   const DescriptorSampling& sampling = {});

// The same sample from descriptors already computed, one Descriptors per image (an empty one
// adds nothing but still counts as an image for the spread).
Eigen::MatrixXf sample_descriptors(const std::vector<Descriptors>& described,
                                   const DictionaryOptions& options,
                                   bool spread_over_images = true);
// The same with the cap and seed given directly (a pooler's descriptor sample, no dictionary).
Eigen::MatrixXf sample_descriptors(const std::vector<Descriptors>& described, int max_samples,
                                   std::uint64_t seed, bool spread_over_images = true);

// learn_dictionary(sample_descriptors(images, sift, options, sampling), options).
Dictionary learn_dictionary(const std::vector<cv::Mat>& images, const DenseSift& sift,
                            const DictionaryOptions& options,
                            const DescriptorSampling& sampling = {});

}  // namespace icub::recognition
