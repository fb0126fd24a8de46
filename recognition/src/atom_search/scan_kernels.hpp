// Hot loops of the exact BCE top-k search, in a baseline (SSE2), an AVX2 + FMA and an AVX-512
// version; the best one the CPU supports is chosen at run time (the project is compiled for
// baseline x86-64; internal, not a public header).
//
// Projected atoms are packed in tiles of kTileWidth atoms: tile t, dimension i, lane l is at
// packed[(t · rank + i) · kTileWidth + l], so one vector load holds one coordinate of 16 atoms.
//
//   const ScanKernels& kernels = scan_kernels();     // the best level, picked once per process
//   kernels.tile_scores(packed, tiles, rank, y, scores);   // kGroupColumns columns at once
//   kernels.offer_seeds(seeds, scores, n);
//   float p = kernels.dot(a, b, 128);
//   int m = kernels.indices_above(scores, norms, scale, threshold, n, out);
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "atom_search/coding_kernels.hpp"

namespace icub::recognition::detail {

inline constexpr int kTileWidth = 16;    // atoms per packed tile (one AVX-512 register)
inline constexpr int kGroupColumns = 4;  // descriptors scored together by tile_scores

struct ScanKernels {
  // Offers to `seeds` atoms with high scores (i < n), as candidates for the threshold of the
  // bound: the best atom of each of 32 interleaved classes (i mod 16 and i / 16 mod 2 for
  // AVX-512, i mod 8 and i / 8 mod 4 for AVX2: one pass without branches), or the true top k
  // (baseline, and when k > 32). Any k atoms give a valid threshold; better ones prune more.
  void (*offer_seeds)(TopK& seeds, const float* scores, int n);
  // Σ a[i] b[i], i < n.
  float (*dot)(const float* a, const float* b, int n);
  // Writes to out the indices i < n with scores[i] + norms[i] · scale ≥ threshold, increasing;
  // returns their count (out must hold n rounded up to a multiple of kTileWidth).
  int (*indices_above)(const float* scores, const float* norms, float scale, float threshold, int n,
                       int* out);
  // scores[g · tiles · kTileWidth + a] = Σ_i packed-atom a's coordinate i · y[g · rank + i] for
  // the kGroupColumns columns g of y (rank × kGroupColumns, column-major) and every atom a of the
  // `tiles` packed tiles.
  void (*tile_scores)(const float* packed, int tiles, int rank, const float* y, float* scores);
  // The same in bfloat16 (AVX-512 BF16 only, else null), twice the multiply-adds per instruction:
  // packed from pack_tiles_bf16, y as rank / 2 pairs per column (bf16_pair). Products of bf16
  // are exact in float and summed in float; the rounding of the inputs to bf16 is the caller's
  // to bound (BoundedTopProducts widens its threshold by it).
  void (*tile_scores_bf16)(const std::uint16_t* packed, int tiles, int rank, const std::uint32_t* y,
                           float* scores) = nullptr;
};

enum class ScanLevel { baseline, avx2, avx512, avx512_bf16 };

// The most capable level this CPU (and OS) supports.
ScanLevel best_scan_level();
// The kernels of `level` (throws icub::Error if the CPU does not support it).
const ScanKernels& scan_kernels(ScanLevel level);
inline const ScanKernels& scan_kernels() {
  return scan_kernels(best_scan_level());
}

// The AVX-512 kernels (scan_kernels_avx512.cpp), only valid where best_scan_level() is at least
// avx512; with `bf16`, also tile_scores_bf16 (only where it is avx512_bf16).
ScanKernels avx512_scan_kernels(bool bf16);

// Packs the columns of `projected` (rank × K) into tiles (K rounded up to kTileWidth, zero pads).
std::vector<float> pack_tiles(const float* projected, int rank, int size);

// Round to nearest even bfloat16 (the high half of a float), with values below the smallest
// normal float flushed to 0 as the BF16 instructions treat them; finite input.
inline std::uint16_t to_bf16(float value) {
  if (std::fabs(value) < std::numeric_limits<float>::min()) return 0;
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  bits += 0x7fffu + ((bits >> 16) & 1u);
  return static_cast<std::uint16_t>(bits >> 16);
}
inline float from_bf16(std::uint16_t half) {
  const std::uint32_t bits = static_cast<std::uint32_t>(half) << 16;
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
inline std::uint32_t bf16_pair(float first, float second) {
  return static_cast<std::uint32_t>(to_bf16(first)) |
         (static_cast<std::uint32_t>(to_bf16(second)) << 16);
}
// As pack_tiles in bf16, coordinate pairs interleaved: tile t, pair p, lane l, element e is at
// [((t · rank / 2 + p) · kTileWidth + l) · 2 + e]; rank must be even.
std::vector<std::uint16_t> pack_tiles_bf16(const float* projected, int rank, int size);

}  // namespace icub::recognition::detail
