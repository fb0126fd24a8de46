// DenseSift — SIFT descriptors on a regular grid, one or several patch sizes (paper §3.1, §5.1),
// built on VLFeat's vl_dsift.
//
// A patch of side P pixels is covered by 4×4 spatial bins of side P/4 (VLFeat's "bin size"); the
// grid samples every `step` pixels, at every scale, on the whole image: a W×H image at one scale
// gives floor((W−P)/step)+1 × floor((H−P)/step)+1 descriptors, row-major (x fastest) per scale,
// scales in `patch_sizes` order. Keypoint centres are VLFeat's frame centres + 0.5 (VLFeat puts
// pixel centres at integers). VLFeat centres its bins on whole pixels, so for the usual even bin
// sizes (P = 8, 16, 24, 32) the first patch spans [0.5, P + 0.5) and keypoint (grid_x, grid_y) is
// centred at (P/2 + 0.5 + step·grid_x, P/2 + 0.5 + step·grid_y); for odd bin sizes the first
// patch spans [0, P), centre P/2 + step·grid. Descriptors are VLFeat's: 8 orientations fastest,
// then 4 x bins, then 4 y bins; orientation 0 is a gradient along +x, 2 along +y (image y points
// down); unit l2 norm. Flat-window mode (VLFeat's fast approximation, far faster,
// docs/tuning.md#dense-sift-window) is the default; `gaussian_window = true` weights each bin with
// the exact Gaussian window instead. Multi-scale images are not smoothed per scale (as in VLFeat's
// vl_phow with `magnif` folded into the bin size).
//
// Low-contrast patches: a patch whose total gradient energy (the descriptor's norm before VLFeat
// normalises it) is below `contrast_threshold` is set to the zero vector instead of being
// normalised, so flat regions do not turn noise into full-strength descriptors. Their keypoints are
// kept (the grid stays regular) and coders map a zero descriptor to a zero code.
//
//   DenseSift sift(DenseSiftOptions{});           // step 4, patch 16
//   Descriptors d = sift.compute(image);          // any size ≥ one patch; colour or grey
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "recognition/types.hpp"

namespace icub {
template <typename Options>
class OptionTable;
}  // namespace icub

namespace icub::recognition {

struct DenseSiftOptions {
  int step = 4;                       // grid spacing in pixels (paper §4: 4)
  std::vector<int> patch_sizes{16};   // patch sides in pixels; multi-scale: {8, 16, 24, 32}
  bool gaussian_window = false;       // false: VLFeat flat window (fast); true: Gaussian window
  float contrast_threshold = 0.005f;  // patches with gradient norm below this become zero vectors
  void check() const;                 // throws icub::Error naming the dotted field ("sift.step")
  static const OptionTable<DenseSiftOptions>& table();  // "sift.step", "sift.patch_sizes", ...
};

// Every SIFT descriptor has 4 × 4 cells of 8 orientation bins.
inline constexpr int kSiftDescriptorSize = 128;

class DenseSift {
 public:
  explicit DenseSift(DenseSiftOptions options);
  // Throws icub::Error if the image is smaller than the largest patch.
  Descriptors compute(const cv::Mat& image) const;
  // Descriptors of a grid whose origin is shifted by (dx, dy) ≥ 0 pixels (stability experiment
  // §3.2): every patch moves by (dx, dy); grid coordinates restart at 0 on the shifted grid,
  // so equal (grid_x, grid_y) pairs patches dx, dy pixels apart. Same cost as compute().
  Descriptors compute_shifted(const cv::Mat& image, int dx, int dy) const;
  const DenseSiftOptions& options() const { return options_; }

 private:
  DenseSiftOptions options_;
};

}  // namespace icub::recognition
