// Coder — maps local descriptors to sparse codes over a dictionary (paper §3.1–3.2).
//
// One interface, four implementations, one registry: a new coder is one new file and one line in
// `make_coder` (recognition/src/coding/coder_registry.cpp; docs/architecture.md#add-a-coder).
//   vq   Vector quantisation / BOW, eq. 3: a single 1 at the nearest atom.
//   sc   Sparse coding, eq. 4: argmin_u ||x − D u||² + λ ||u||₁ (feature-sign search).
//   llc  Locality-constrained linear coding, eq. 5 (approximated LLC: k nearest atoms, ridge term).
//   bce  Best Code Entries, eq. 7: the k atoms with the largest dot product, value = dot product
//        (no clipping, no normalisation); exact (one matrix product) or approximate ("bce-ann":
//        the k nearest atoms in L2 from our own randomised kd-forest with c comparisons, as the
//        iCub coder does with a kd-tree; the same atoms as exact when the atoms have equal norms),
//        value = dot product.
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

#include "recognition/dictionary.hpp"
#include "recognition/types.hpp"

namespace icub::recognition {

enum class CoderType { vq, sc, llc, bce };

struct CoderOptions {
  CoderType type = CoderType::bce;
  int neighbours = 5;       // k for LLC and BCE (paper §4: 5)
  float lambda = 0.1f;      // SC sparsity weight λ in ||x − Du||² + λ||u||₁ (paper §4: 0.1)
  float llc_ridge = 1e-4f;  // LLC: ridge added to the local covariance, times its trace
  bool bce_approximate = false;  // BCE: kd-forest nearest atoms instead of exact top-k products
  int bce_comparisons = 500;     // BCE approximate: c, comparisons per query (paper §4: 500)
  int bce_trees = 4;             // BCE approximate: trees in the kd-forest
  void check() const;
};

class Coder {
 public:
  virtual ~Coder() = default;
  // `descriptors` is d × M; returns K × M codes.
  virtual Codes encode(const Eigen::MatrixXf& descriptors) const = 0;
  virtual std::string name() const = 0;  // "vq", "sc", "llc", "bce" or "bce-ann"
  virtual int dictionary_size() const = 0;
};

std::unique_ptr<Coder> make_coder(const CoderOptions& options,
                                  std::shared_ptr<const Dictionary> dictionary);

// "vq" | "sc" | "llc" | "bce"  ⇄  CoderType; parse throws icub::Error (bad_usage) naming the value.
CoderType parse_coder_type(const std::string& name);
std::string to_string(CoderType type);

}  // namespace icub::recognition
