// Dictionary — the K atoms D = [μ_1 … μ_K] ∈ R^{d×K} that coders express descriptors in
// (paper §3.1 eq. 1, §5.3).
//
// Learned by k-means (VLFeat, Elkan or ANN, k-means++ initialisation, seeded) on a random sample
// of at most `max_samples` training descriptors (paper: 1 M), or sampled at random from the data
// (§5.3 "random dictionary"). Zero descriptors (low-contrast patches) are never used.
//
//   Dictionary d = learn_dictionary(descriptor_matrix, DictionaryOptions{});
//   d.save("dict.bin");  Dictionary e = Dictionary::load("dict.bin");
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "common/enum_names.hpp"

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

}  // namespace icub::recognition
