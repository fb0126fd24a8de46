#include "recognition/normalization.hpp"

#include <cmath>

#include "common/error.hpp"

namespace icub::recognition {

void power_normalize(Representation& z, float alpha) {
  if (alpha == 1.0f) return;
  for (auto& v : z) {
    if (v == 0.0f) continue;
    v = std::copysign(std::pow(std::abs(v), alpha), v);
  }
}

void l2_normalize(Representation& z) {
  const float norm = z.norm();
  if (norm > 0.0f) z /= norm;
}

void normalize(Representation& z, const NormalizationOptions& options) {
  power_normalize(z, options.power);
  if (options.l2) l2_normalize(z);
}

}  // namespace icub::recognition
