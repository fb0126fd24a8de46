// Hot loops of the exact BCE top-k search, with an AVX2 + FMA version chosen at run time (the
// project is compiled for baseline x86-64, i.e. SSE2; internal, not a public header).
//
//   const ScanKernels& kernels = scan_kernels();     // picked once per process
//   float p = kernels.dot(a, b, 128);
//   int m = kernels.indices_above(scores, norms, scale, threshold, n, out);
#pragma once

#include "coding_kernels.hpp"

namespace icub::recognition::detail {

struct ScanKernels {
  // top.offer(i, scores[i]) for i < n (same result as TopK::offer_all).
  void (*offer_all)(TopK& top, const float* scores, int n);
  // Σ a[i] b[i], i < n.
  float (*dot)(const float* a, const float* b, int n);
  // Writes to out the indices i < n with scores[i] + norms[i] · scale ≥ threshold, increasing;
  // returns their count (out must hold n).
  int (*indices_above)(const float* scores, const float* norms, float scale, float threshold, int n,
                       int* out);
};

const ScanKernels& scan_kernels();

}  // namespace icub::recognition::detail
