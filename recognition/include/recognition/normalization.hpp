// Normalisation of a pooled representation before the linear classifier (paper §5.4).
//
// Power normalisation (eq. 16): v_i ← sign(v_i) |v_i|^α with 0 ≤ α ≤ 1 (α = 1: none; α = 0.5:
// square root, the Bhattacharyya/Hellinger map; the paper's "n-root" is α = 1/n). Then l2:
// v ← v / ||v||₂. Both are GLOBAL, on the whole concatenated vector z = [φ_1 … φ_S] — power per
// element first (it is element-wise, so per cell and global coincide), then one l2 over all cells,
// which keeps the relative weight of the pyramid cells. A zero vector stays zero.
//
//   NormalizationOptions options{.power = 0.5f};
//   normalize(z, options);
#pragma once

#include "recognition/types.hpp"

namespace icub {
template <typename Options>
class OptionTable;
}  // namespace icub

namespace icub::recognition {

struct NormalizationOptions {
  float power = 1.0f;  // α of eq. 16; 1 disables it (paper's experiments: l2 only by default)
  bool l2 = true;      // divide by the global Euclidean norm afterwards
  void check() const;  // throws icub::Error naming the dotted field ("normalization.power")
  static const OptionTable<NormalizationOptions>& table();
};

void power_normalize(Representation& z, float alpha);  // eq. 16, element-wise
void l2_normalize(Representation& z);                  // no-op on a zero vector
void normalize(Representation& z, const NormalizationOptions& options);

}  // namespace icub::recognition
