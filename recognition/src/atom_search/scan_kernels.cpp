// Baseline and AVX2 + FMA kernels of scan_kernels.hpp, tile packing, and the run-time choice
// (the AVX-512 kernels are in scan_kernels_avx512.cpp).
#include "atom_search/scan_kernels.hpp"

#include <immintrin.h>

#include <cstddef>

#include "common/error.hpp"

namespace icub::recognition::detail {
namespace {

void offer_seeds_baseline(TopK& seeds, const float* scores, int n) {
  seeds.offer_all(scores, n);
}

float dot_baseline(const float* a, const float* b, int n) {
  float sum[4] = {0, 0, 0, 0};  // four partial sums: lets the compiler use SSE2
  int i = 0;
  for (; i + 4 <= n; i += 4)
    for (int l = 0; l < 4; ++l) sum[l] += a[i + l] * b[i + l];
  float total = (sum[0] + sum[1]) + (sum[2] + sum[3]);
  for (; i < n; ++i) total += a[i] * b[i];
  return total;
}

int indices_above_baseline(const float* scores, const float* norms, float scale, float threshold,
                           int n, int* out) {
  int count = 0;
  for (int i = 0; i < n; ++i)
    if (scores[i] + norms[i] * scale >= threshold) out[count++] = i;
  return count;
}

// Two columns at a time, 2 × 4 SSE2 accumulators (left to itself, GCC vectorised the plain loops
// over the coordinates instead of the lanes, much slower; docs/tuning.md#scan-kernels).
void tile_scores_baseline(const float* packed, int tiles, int rank, const float* y, float* scores) {
  static_assert(kGroupColumns % 2 == 0 && kTileWidth == 16);
  const int stride = tiles * kTileWidth;
  for (int t = 0; t < tiles; ++t) {
    const float* tile = packed + static_cast<std::ptrdiff_t>(t) * rank * kTileWidth;
    for (int g = 0; g < kGroupColumns; g += 2) {
      float* out0 = scores + g * stride + t * kTileWidth;
      float* out1 = out0 + stride;
#if defined(__SSE2__)
      __m128 c0[4], c1[4];
      for (int q = 0; q < 4; ++q) c0[q] = c1[q] = _mm_setzero_ps();
      for (int i = 0; i < rank; ++i) {
        const __m128 b0 = _mm_set1_ps(y[g * rank + i]), b1 = _mm_set1_ps(y[(g + 1) * rank + i]);
        for (int q = 0; q < 4; ++q) {
          const __m128 a = _mm_loadu_ps(tile + i * kTileWidth + 4 * q);
          c0[q] = _mm_add_ps(c0[q], _mm_mul_ps(a, b0));
          c1[q] = _mm_add_ps(c1[q], _mm_mul_ps(a, b1));
        }
      }
      for (int q = 0; q < 4; ++q) {
        _mm_storeu_ps(out0 + 4 * q, c0[q]);
        _mm_storeu_ps(out1 + 4 * q, c1[q]);
      }
#else
      for (int l = 0; l < kTileWidth; ++l) {
        float sum0 = 0.0f, sum1 = 0.0f;
        for (int i = 0; i < rank; ++i) {
          sum0 += tile[i * kTileWidth + l] * y[g * rank + i];
          sum1 += tile[i * kTileWidth + l] * y[(g + 1) * rank + i];
        }
        out0[l] = sum0;
        out1[l] = sum1;
      }
#endif
    }
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2,fma"))) float dot_avx2(const float* a, const float* b, int n) {
  __m256 s0 = _mm256_setzero_ps(), s1 = _mm256_setzero_ps();
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    s0 = _mm256_fmadd_ps(_mm256_loadu_ps(a + i), _mm256_loadu_ps(b + i), s0);
    s1 = _mm256_fmadd_ps(_mm256_loadu_ps(a + i + 8), _mm256_loadu_ps(b + i + 8), s1);
  }
  for (; i + 8 <= n; i += 8)
    s0 = _mm256_fmadd_ps(_mm256_loadu_ps(a + i), _mm256_loadu_ps(b + i), s0);
  const __m256 s = _mm256_add_ps(s0, s1);
  __m128 h = _mm_add_ps(_mm256_castps256_ps128(s), _mm256_extractf128_ps(s, 1));
  h = _mm_add_ps(h, _mm_movehl_ps(h, h));
  h = _mm_add_ss(h, _mm_shuffle_ps(h, h, 1));
  float total = _mm_cvtss_f32(h);
  for (; i < n; ++i) total += a[i] * b[i];
  return total;
}

// The best of each of 32 classes (lane i mod 8 of block i / 8 mod 4): four independent chains of
// compare-and-blend, then 32 offers.
__attribute__((target("avx2,fma"))) void offer_seeds_avx2(TopK& seeds, const float* scores, int n) {
  const int blocks = n / 8;
  if (blocks < 4 || seeds.capacity() > 32) return seeds.offer_all(scores, n);
  __m256 best[4];
  __m256i at[4];
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int c = 0; c < 4; ++c) {
    best[c] = _mm256_loadu_ps(scores + 8 * c);
    at[c] = _mm256_add_epi32(lanes, _mm256_set1_epi32(8 * c));
  }
  int b = 4;
  for (; b + 4 <= blocks; b += 4)
    for (int c = 0; c < 4; ++c) {
      const __m256 v = _mm256_loadu_ps(scores + 8 * (b + c));
      const __m256 better = _mm256_cmp_ps(v, best[c], _CMP_GT_OQ);
      best[c] = _mm256_blendv_ps(best[c], v, better);
      at[c] = _mm256_castps_si256(_mm256_blendv_ps(
          _mm256_castsi256_ps(at[c]),
          _mm256_castsi256_ps(_mm256_add_epi32(lanes, _mm256_set1_epi32(8 * (b + c)))), better));
    }
  float values[32];
  int indices[32];
  for (int c = 0; c < 4; ++c) {
    _mm256_storeu_ps(values + 8 * c, best[c]);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(indices + 8 * c), at[c]);
  }
  for (int c = 0; c < 32; ++c) seeds.offer(indices[c], values[c]);
  for (int i = 8 * b; i < n; ++i) seeds.offer(i, scores[i]);
}

__attribute__((target("avx2,fma"))) int indices_above_avx2(const float* scores, const float* norms,
                                                           float scale, float threshold, int n,
                                                           int* out) {
  const __m256 s = _mm256_set1_ps(scale), t = _mm256_set1_ps(threshold);
  int count = 0, i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 bound =
        _mm256_fmadd_ps(_mm256_loadu_ps(norms + i), s, _mm256_loadu_ps(scores + i));
    unsigned mask = static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(bound, t, _CMP_GE_OQ)));
    while (mask) {
      out[count++] = i + __builtin_ctz(mask);
      mask &= mask - 1;
    }
  }
  for (; i < n; ++i)
    if (scores[i] + norms[i] * scale >= threshold) out[count++] = i;
  return count;
}

// One tile (16 atoms = 2 registers) × kGroupColumns columns per step: 8 accumulators.
__attribute__((target("avx2,fma"))) void tile_scores_avx2(const float* packed, int tiles, int rank,
                                                          const float* y, float* scores) {
  static_assert(kGroupColumns == 4 && kTileWidth == 16);
  const int stride = tiles * kTileWidth;
  for (int t = 0; t < tiles; ++t) {
    const float* tile = packed + static_cast<std::ptrdiff_t>(t) * rank * kTileWidth;
    __m256 c[4][2];
    for (auto& column : c) column[0] = column[1] = _mm256_setzero_ps();
    for (int i = 0; i < rank; ++i) {
      const __m256 a0 = _mm256_loadu_ps(tile + i * kTileWidth);
      const __m256 a1 = _mm256_loadu_ps(tile + i * kTileWidth + 8);
      for (int g = 0; g < 4; ++g) {
        const __m256 b = _mm256_broadcast_ss(y + g * rank + i);
        c[g][0] = _mm256_fmadd_ps(a0, b, c[g][0]);
        c[g][1] = _mm256_fmadd_ps(a1, b, c[g][1]);
      }
    }
    for (int g = 0; g < 4; ++g) {
      _mm256_storeu_ps(scores + g * stride + t * kTileWidth, c[g][0]);
      _mm256_storeu_ps(scores + g * stride + t * kTileWidth + 8, c[g][1]);
    }
  }
}
#endif

ScanLevel detect_level() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f"))
    return __builtin_cpu_supports("avx512bf16") ? ScanLevel::avx512_bf16 : ScanLevel::avx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return ScanLevel::avx2;
#endif
  return ScanLevel::baseline;
}

}  // namespace

ScanLevel best_scan_level() {
  static const ScanLevel level = detect_level();
  return level;
}

const ScanKernels& scan_kernels(ScanLevel level) {
  if (static_cast<int>(level) > static_cast<int>(best_scan_level()))
    throw Error("scan kernels: this CPU does not support the requested instruction set");
  static const ScanKernels baseline{offer_seeds_baseline, dot_baseline, indices_above_baseline,
                                    tile_scores_baseline, nullptr};
#if defined(__x86_64__) && defined(__GNUC__)
  static const ScanKernels avx2{offer_seeds_avx2, dot_avx2, indices_above_avx2, tile_scores_avx2,
                                nullptr};
  if (level == ScanLevel::avx2) return avx2;
  if (level == ScanLevel::avx512) {
    static const ScanKernels avx512 = avx512_scan_kernels(false);
    return avx512;
  }
  if (level == ScanLevel::avx512_bf16) {
    static const ScanKernels avx512_bf16 = avx512_scan_kernels(true);
    return avx512_bf16;
  }
#endif
  return baseline;
}

std::vector<float> pack_tiles(const float* projected, int rank, int size) {
  const int tiles = (size + kTileWidth - 1) / kTileWidth;
  std::vector<float> packed(static_cast<std::size_t>(tiles) * rank * kTileWidth, 0.0f);
  for (int a = 0; a < size; ++a)
    for (int i = 0; i < rank; ++i)
      packed[(static_cast<std::size_t>(a / kTileWidth) * rank + i) * kTileWidth + a % kTileWidth] =
          projected[static_cast<std::size_t>(a) * rank + i];
  return packed;
}

}  // namespace icub::recognition::detail

namespace icub::recognition::detail {

std::vector<std::uint16_t> pack_tiles_bf16(const float* projected, int rank, int size) {
  if (rank % 2) throw Error("pack_tiles_bf16: the rank must be even");
  const int tiles = (size + kTileWidth - 1) / kTileWidth, pairs = rank / 2;
  std::vector<std::uint16_t> packed(static_cast<std::size_t>(tiles) * rank * kTileWidth, 0);
  for (int a = 0; a < size; ++a)
    for (int i = 0; i < rank; ++i)
      packed[((static_cast<std::size_t>(a / kTileWidth) * pairs + i / 2) * kTileWidth +
              a % kTileWidth) *
                 2 +
             i % 2] = to_bf16(projected[static_cast<std::size_t>(a) * rank + i]);
  return packed;
}

}  // namespace icub::recognition::detail
