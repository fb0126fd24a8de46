// Internal: the constructors of the four coders, used by make_coder (coder_registry.cpp).
#pragma once

#include <memory>

#include "recognition/coder.hpp"

namespace icub::recognition::detail {

std::unique_ptr<Coder> make_vq_coder(std::shared_ptr<const Dictionary> dictionary);
std::unique_ptr<Coder> make_sparse_coder(const CoderOptions& options,
                                         std::shared_ptr<const Dictionary> dictionary);
std::unique_ptr<Coder> make_llc_coder(const CoderOptions& options,
                                      std::shared_ptr<const Dictionary> dictionary);
std::unique_ptr<Coder> make_bce_coder(const CoderOptions& options,
                                      std::shared_ptr<const Dictionary> dictionary);

}  // namespace icub::recognition::detail
