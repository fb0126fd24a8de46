// make_coder (see coder.hpp). A new coder: one file, one CoderType name and one case here.
#include <string>

#include "coding/coders.hpp"
#include "common/error.hpp"

namespace icub::recognition {

std::unique_ptr<Coder> make_coder(const CoderOptions& options,
                                  std::shared_ptr<const Dictionary> dictionary) {
  options.check();
  if (!dictionary || dictionary->size() == 0)
    throw usage_error("a coder needs a non-empty dictionary", "dictionary");
  if (options.type != CoderType::vq && options.type != CoderType::sc &&
      options.neighbours > dictionary->size())
    throw usage_error("neighbours k = " + std::to_string(options.neighbours) +
                          " exceeds the dictionary size " + std::to_string(dictionary->size()),
                      "coder.neighbours");
  switch (options.type) {
    case CoderType::vq:
      return detail::make_vq_coder(std::move(dictionary));
    case CoderType::sc:
      return detail::make_sparse_coder(options, std::move(dictionary));
    case CoderType::llc:
      return detail::make_llc_coder(options, std::move(dictionary));
    case CoderType::bce:
    case CoderType::bce_ann:
      return detail::make_bce_coder(options, std::move(dictionary));
  }
  throw usage_error("unknown coder type", "coder.type");
}

}  // namespace icub::recognition
