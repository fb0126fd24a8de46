// Coder — maps local descriptors to sparse codes over a dictionary (paper §3.1–3.2).
//
// One interface, four implementations, one registry: a new coder is one new file and one line in
// `make_coder` (recognition/src/coding/coder_registry.cpp; docs/architecture.md#add-a-coder).
//   vq   Vector quantisation / BOW, eq. 3: a single 1 at the nearest atom.
//   sc   Sparse coding, eq. 4: argmin_u ||x − D u||² + λ ||u||₁ (feature-sign search).
//   llc  Locality-constrained linear coding, eq. 5 (approximated LLC: k nearest atoms, ridge term).
//   bce  Best Code Entries, eq. 7: the k atoms with the largest dot product, value = dot product
//        (no clipping, no normalisation); exact (one matrix product).
//   bce-ann  Approximate BCE: the k nearest atoms in L2 from our own randomised kd-forest with c
//        comparisons (as the iCub coder does with a kd-tree; the same atoms as exact BCE when the
//        atoms have equal norms), value = dot product.
// A zero descriptor (low-contrast patch) always gets a zero code.
//
// Cost: vq, llc and exact bce are one K × d × M matrix product (OpenBLAS, one thread per call)
// plus an O(K) top-k scan per descriptor; sc adds the active-set iterations of feature-sign
// search (O(K·T) per iteration, T active atoms); bce-ann costs c distance evaluations per
// descriptor, independent of K (at K = 1024, c = 500 is half the dictionary, so it is slower
// than the GEMM there; it pays off for large K).
//
// Coders are immutable after construction and safe to share between threads (the approximate
// BCE keeps its kd-forest read-only and gives every encode call its own search scratch,
// recognition/src/atom_search/kd_forest.hpp).
//
//   auto coder = make_coder(CoderOptions{.type = CoderType::bce}, dictionary);
//   Codes u = coder->encode(descriptors.values);   // K × M sparse
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "common/enum_names.hpp"
#include "recognition/dictionary.hpp"
#include "recognition/types.hpp"

namespace icub {
template <typename Options>
class OptionTable;
}  // namespace icub

namespace icub::recognition {

enum class CoderType { vq, sc, llc, bce, bce_ann };
inline constexpr auto kCoderTypeNames =
    enum_names<CoderType>("coder", {{CoderType::vq, "vq"},
                                    {CoderType::sc, "sc"},
                                    {CoderType::llc, "llc"},
                                    {CoderType::bce, "bce"},
                                    {CoderType::bce_ann, "bce-ann"}});
// "vq" | "sc" | "llc" | "bce" | "bce-ann"  ⇄  CoderType (= Coder::name()); parse throws
// icub::Error (bad_usage, field "coder.type") listing the valid names.
inline std::string to_string(CoderType type) {
  return kCoderTypeNames.print(type);
}
inline CoderType parse_coder_type(std::string_view name) {
  try {
    return kCoderTypeNames.parse(name);
  } catch (Error& e) {
    throw e.field("coder.type");
  }
}

struct CoderOptions {
  CoderType type = CoderType::bce;
  int neighbours = 5;       // k for LLC and BCE (paper §4: 5)
  float lambda = 0.1f;      // SC sparsity weight λ in ||x − Du||² + λ||u||₁ (paper §4: 0.1)
  float llc_ridge = 1e-4f;  // LLC: ridge added to the local covariance, times its trace
  int bce_comparisons = 500;  // bce-ann: c, comparisons per query (paper §4: 500)
  int bce_trees = 4;          // bce-ann: trees in the kd-forest
  void check() const;         // throws icub::Error (bad_usage) naming the dotted field
  static const OptionTable<CoderOptions>& table();  // "coder.type", "coder.neighbours", ...
};

class Coder {
 public:
  virtual ~Coder() = default;
  // `descriptors` is d × M; returns K × M codes.
  virtual Codes encode(const Eigen::MatrixXf& descriptors) const = 0;
  virtual std::string name() const = 0;  // to_string(CoderType): "vq", ..., "bce-ann"
  virtual int dictionary_size() const = 0;
};

std::unique_ptr<Coder> make_coder(const CoderOptions& options,
                                  std::shared_ptr<const Dictionary> dictionary);

}  // namespace icub::recognition
