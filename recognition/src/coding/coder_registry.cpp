// make_coder and the coder names (see coder.hpp). A new coder: one file and one case here.
#include <string>

#include "atom_search/coding_kernels.hpp"
#include "coding/coders.hpp"
#include "common/error.hpp"

namespace icub::recognition {

void CoderOptions::check() const {
  if (neighbours < 1 || neighbours > detail::TopK::kMaxK)
    throw usage_error("neighbours k must be in [1, " + std::to_string(detail::TopK::kMaxK) +
                          "], got " + std::to_string(neighbours),
                      "CoderOptions.neighbours");
  if (!(lambda > 0.0f)) throw usage_error("sparse coding λ must be > 0", "CoderOptions.lambda");
  if (!(llc_ridge >= 0.0f)) throw usage_error("LLC ridge must be ≥ 0", "CoderOptions.llc_ridge");
  if (bce_comparisons < 1)
    throw usage_error("kd-forest comparisons c must be ≥ 1", "CoderOptions.bce_comparisons");
  if (bce_trees < 1) throw usage_error("kd-forest needs ≥ 1 tree", "CoderOptions.bce_trees");
}

std::unique_ptr<Coder> make_coder(const CoderOptions& options,
                                  std::shared_ptr<const Dictionary> dictionary) {
  options.check();
  if (!dictionary || dictionary->size() == 0)
    throw usage_error("a coder needs a non-empty dictionary", "dictionary");
  if (options.type != CoderType::vq && options.type != CoderType::sc &&
      options.neighbours > dictionary->size())
    throw usage_error("neighbours k = " + std::to_string(options.neighbours) +
                          " exceeds the dictionary size " + std::to_string(dictionary->size()),
                      "CoderOptions.neighbours");
  switch (options.type) {
    case CoderType::vq:
      return detail::make_vq_coder(std::move(dictionary));
    case CoderType::sc:
      return detail::make_sparse_coder(options, std::move(dictionary));
    case CoderType::llc:
      return detail::make_llc_coder(options, std::move(dictionary));
    case CoderType::bce:
      return detail::make_bce_coder(options, std::move(dictionary));
  }
  throw Error("unknown coder type").field("CoderOptions.type");
}

CoderType parse_coder_type(const std::string& name) {
  if (name == "vq") return CoderType::vq;
  if (name == "sc") return CoderType::sc;
  if (name == "llc") return CoderType::llc;
  if (name == "bce") return CoderType::bce;
  throw usage_error("unknown coder '" + name + "' (expected vq, sc, llc or bce)", "coder");
}

std::string to_string(CoderType type) {
  switch (type) {
    case CoderType::vq:
      return "vq";
    case CoderType::sc:
      return "sc";
    case CoderType::llc:
      return "llc";
    case CoderType::bce:
      return "bce";
  }
  return "unknown";
}

}  // namespace icub::recognition
