// Baseline and AVX2 + FMA kernels of scan_kernels.hpp.
#include "scan_kernels.hpp"

#include <immintrin.h>

namespace icub::recognition::detail {
namespace {

void offer_all_baseline(TopK& top, const float* scores, int n) {
  top.offer_all(scores, n);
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

__attribute__((target("avx2,fma"))) void offer_all_avx2(TopK& top, const float* scores, int n) {
  int i = 0;
  for (; i < n && top.size() < top.capacity(); ++i) top.offer(i, scores[i]);
  for (; i + 8 <= n; i += 8) {
    const __m256 threshold = _mm256_set1_ps(top.score(top.size() - 1));
    if (_mm256_movemask_ps(_mm256_cmp_ps(_mm256_loadu_ps(scores + i), threshold, _CMP_GT_OQ)) == 0)
      continue;
    for (int j = i; j < i + 8; ++j) top.offer(j, scores[j]);
  }
  for (; i < n; ++i) top.offer(i, scores[i]);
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
#endif

ScanKernels choose() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    return {offer_all_avx2, dot_avx2, indices_above_avx2};
#endif
  return {offer_all_baseline, dot_baseline, indices_above_baseline};
}

}  // namespace

const ScanKernels& scan_kernels() {
  static const ScanKernels kernels = choose();
  return kernels;
}

}  // namespace icub::recognition::detail
