// AVX-512 (F) kernels of scan_kernels.hpp, compiled with a target attribute so the rest of the
// project stays baseline x86-64; scan_kernels() hands them out only where the CPU has AVX-512.
//
// GCC 12 reports the _mm*_undefined_*() inside some AVX-512 intrinsics (reduce_add, maskz_loadu)
// as uninitialised (a false positive), hence the pragmas before the include.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <cstddef>
#include <limits>

#include "atom_search/scan_kernels.hpp"
#include "common/error.hpp"

namespace icub::recognition::detail {

#if defined(__x86_64__) && defined(__GNUC__)
namespace {

#define ICUB_AVX512 __attribute__((target("avx512f")))

ICUB_AVX512 __mmask16 first_lanes(int n) {
  return static_cast<__mmask16>(n >= 16 ? 0xffffu : (1u << n) - 1u);
}

// The best of each of 32 classes (lane i mod 16 of block i / 16 mod 2): two independent chains of
// compare-and-blend, then the k best of the 32 winners.
ICUB_AVX512 void offer_seeds_avx512(TopK& seeds, const float* scores, int n) {
  const int blocks = n / 16;
  if (blocks < 2 || seeds.capacity() > 32) return seeds.offer_all(scores, n);
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  __m512 best0 = _mm512_loadu_ps(scores), best1 = _mm512_loadu_ps(scores + 16);
  __m512i at0 = lanes, at1 = _mm512_add_epi32(lanes, _mm512_set1_epi32(16));
  int b = 2;
  for (; b + 2 <= blocks; b += 2) {
    const __m512i index0 = _mm512_add_epi32(lanes, _mm512_set1_epi32(16 * b));
    const __m512 v0 = _mm512_loadu_ps(scores + 16 * b), v1 = _mm512_loadu_ps(scores + 16 * b + 16);
    const __mmask16 better0 = _mm512_cmp_ps_mask(v0, best0, _CMP_GT_OQ);
    const __mmask16 better1 = _mm512_cmp_ps_mask(v1, best1, _CMP_GT_OQ);
    best0 = _mm512_mask_blend_ps(better0, best0, v0);
    best1 = _mm512_mask_blend_ps(better1, best1, v1);
    at0 = _mm512_mask_blend_epi32(better0, at0, index0);
    at1 = _mm512_mask_blend_epi32(better1, at1, _mm512_add_epi32(index0, _mm512_set1_epi32(16)));
  }
  // The k best of the 32 class winners, by repeated maximum (no insertion sort, few branches).
  int indices[32];
  _mm512_storeu_si512(indices, at0);
  _mm512_storeu_si512(indices + 16, at1);
  const __m512 taken = _mm512_set1_ps(-std::numeric_limits<float>::infinity());
  for (int s = 0; s < seeds.capacity(); ++s) {
    const float top = _mm512_reduce_max_ps(_mm512_max_ps(best0, best1));
    const __m512 tops = _mm512_set1_ps(top);
    const __mmask16 in0 = _mm512_cmp_ps_mask(best0, tops, _CMP_EQ_OQ);
    const __mmask16 in1 = _mm512_cmp_ps_mask(best1, tops, _CMP_EQ_OQ);
    if (in0 == 0 && in1 == 0) break;  // only NaN or −∞ left
    const int lane = __builtin_ctz(in0 ? in0 : in1);
    const __mmask16 one = static_cast<__mmask16>(1u << lane);
    if (in0) {
      best0 = _mm512_mask_mov_ps(best0, one, taken);
      seeds.offer(indices[lane], top);
    } else {
      best1 = _mm512_mask_mov_ps(best1, one, taken);
      seeds.offer(indices[16 + lane], top);
    }
  }
  for (int i = 16 * b; i < n; ++i) seeds.offer(i, scores[i]);
}

ICUB_AVX512 float dot_avx512(const float* a, const float* b, int n) {
  __m512 s0 = _mm512_setzero_ps(), s1 = _mm512_setzero_ps();
  int i = 0;
  for (; i + 32 <= n; i += 32) {
    s0 = _mm512_fmadd_ps(_mm512_loadu_ps(a + i), _mm512_loadu_ps(b + i), s0);
    s1 = _mm512_fmadd_ps(_mm512_loadu_ps(a + i + 16), _mm512_loadu_ps(b + i + 16), s1);
  }
  for (; i < n; i += 16) {
    const __mmask16 m = first_lanes(n - i);
    s0 = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(m, a + i), _mm512_maskz_loadu_ps(m, b + i), s0);
  }
  return _mm512_reduce_add_ps(_mm512_add_ps(s0, s1));
}

// Compress into a register, then one full store: a compress straight to memory is microcoded and
// slow on some CPUs (AMD Zen 4). The full store is why out must hold n rounded up to 16.
ICUB_AVX512 int indices_above_avx512(const float* scores, const float* norms, float scale,
                                     float threshold, int n, int* out) {
  const __m512 s = _mm512_set1_ps(scale), t = _mm512_set1_ps(threshold);
  const __m512i step = _mm512_set1_epi32(16);
  __m512i index = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  int count = 0;
  // Without a branch: few scores pass, scattered, so a test per block would mispredict.
  for (int i = 0; i < n; i += 16, index = _mm512_add_epi32(index, step)) {
    const __mmask16 valid = first_lanes(n - i);
    const __m512 bound = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(valid, norms + i), s,
                                         _mm512_maskz_loadu_ps(valid, scores + i));
    const __mmask16 above = _mm512_mask_cmp_ps_mask(valid, bound, t, _CMP_GE_OQ);
    _mm512_storeu_si512(out + count, _mm512_maskz_compress_epi32(above, index));
    count += __builtin_popcount(above);
  }
  return count;
}

// Two tiles (32 atoms) × kGroupColumns columns per step: 8 accumulators, 2 loads of atoms and
// 4 broadcasts per 8 FMAs.
ICUB_AVX512 void tile_scores_avx512(const float* packed, int tiles, int rank, const float* y,
                                    float* scores) {
  static_assert(kGroupColumns == 4 && kTileWidth == 16);
  const int stride = tiles * kTileWidth;
  const std::ptrdiff_t tile_size = static_cast<std::ptrdiff_t>(rank) * kTileWidth;
  int t = 0;
  for (; t + 2 <= tiles; t += 2) {
    const float* a = packed + t * tile_size;
    __m512 c[4][2];
    for (auto& column : c) column[0] = column[1] = _mm512_setzero_ps();
    for (int i = 0; i < rank; ++i) {
      const __m512 a0 = _mm512_loadu_ps(a + i * kTileWidth);
      const __m512 a1 = _mm512_loadu_ps(a + tile_size + i * kTileWidth);
      for (int g = 0; g < 4; ++g) {
        const __m512 b = _mm512_set1_ps(y[g * rank + i]);
        c[g][0] = _mm512_fmadd_ps(a0, b, c[g][0]);
        c[g][1] = _mm512_fmadd_ps(a1, b, c[g][1]);
      }
    }
    for (int g = 0; g < 4; ++g) {
      _mm512_storeu_ps(scores + g * stride + t * kTileWidth, c[g][0]);
      _mm512_storeu_ps(scores + g * stride + (t + 1) * kTileWidth, c[g][1]);
    }
  }
  if (t < tiles) {  // odd tile count: the last tile alone
    const float* a = packed + t * tile_size;
    __m512 c[4];
    for (auto& column : c) column = _mm512_setzero_ps();
    for (int i = 0; i < rank; ++i) {
      const __m512 a0 = _mm512_loadu_ps(a + i * kTileWidth);
      for (int g = 0; g < 4; ++g) c[g] = _mm512_fmadd_ps(a0, _mm512_set1_ps(y[g * rank + i]), c[g]);
    }
    for (int g = 0; g < 4; ++g) _mm512_storeu_ps(scores + g * stride + t * kTileWidth, c[g]);
  }
}

__attribute__((target("avx512f,avx512bf16"), always_inline)) inline __m512 dot(__m512 sum,
                                                                               __m512i a,
                                                                               __m512i b) {
  return _mm512_dpbf16_ps(sum, (__m512bh)a, (__m512bh)b);
}

// As tile_scores_avx512 with one bf16 dot-product instruction per coordinate pair.
__attribute__((target("avx512f,avx512bf16"))) void tile_scores_bf16_avx512(
    const std::uint16_t* packed, int tiles, int rank, const std::uint32_t* y, float* scores) {
  static_assert(kGroupColumns == 4 && kTileWidth == 16);
  const int stride = tiles * kTileWidth, pairs = rank / 2;
  const std::ptrdiff_t tile_size = static_cast<std::ptrdiff_t>(rank) * kTileWidth;  // elements
  int t = 0;
  for (; t + 2 <= tiles; t += 2) {
    const std::uint16_t* a = packed + t * tile_size;
    __m512 c[4][2];
    for (auto& column : c) column[0] = column[1] = _mm512_setzero_ps();
    for (int p = 0; p < pairs; ++p) {
      const __m512i a0 = _mm512_loadu_si512(a + p * 2 * kTileWidth);
      const __m512i a1 = _mm512_loadu_si512(a + tile_size + p * 2 * kTileWidth);
      for (int g = 0; g < 4; ++g) {
        const __m512i b = _mm512_set1_epi32(static_cast<int>(y[g * pairs + p]));
        c[g][0] = dot(c[g][0], a0, b);
        c[g][1] = dot(c[g][1], a1, b);
      }
    }
    for (int g = 0; g < 4; ++g) {
      _mm512_storeu_ps(scores + g * stride + t * kTileWidth, c[g][0]);
      _mm512_storeu_ps(scores + g * stride + (t + 1) * kTileWidth, c[g][1]);
    }
  }
  if (t < tiles) {
    const std::uint16_t* a = packed + t * tile_size;
    __m512 c[4];
    for (auto& column : c) column = _mm512_setzero_ps();
    for (int p = 0; p < pairs; ++p) {
      const __m512i a0 = _mm512_loadu_si512(a + p * 2 * kTileWidth);
      for (int g = 0; g < 4; ++g)
        c[g] = dot(c[g], a0, _mm512_set1_epi32(static_cast<int>(y[g * pairs + p])));
    }
    for (int g = 0; g < 4; ++g) _mm512_storeu_ps(scores + g * stride + t * kTileWidth, c[g]);
  }
}

#undef ICUB_AVX512

}  // namespace

ScanKernels avx512_scan_kernels(bool bf16) {
  return {offer_seeds_avx512, dot_avx512, indices_above_avx512, tile_scores_avx512,
          bf16 ? tile_scores_bf16_avx512 : nullptr};
}
#else
ScanKernels avx512_scan_kernels() {
  throw Error("scan kernels: AVX-512 needs an x86-64 build");
}
#endif

}  // namespace icub::recognition::detail
