// Code stability under a small shift of the descriptor grid — the experiment of the paper's Fig. 5
// (§3.2 "Stability of Coding Methods").
//
// For every image, dense SIFT descriptors are computed on the regular grid and on the same grid
// shifted by `shift` pixels along x; descriptors with the same grid coordinate (grid_x, grid_y,
// scale) are paired, both are coded, and per coder we measure
//   msd              the mean over pairs of the squared difference ||u − u'||² of the two codes;
//   normalized_msd   the same for the codes scaled to unit l2 norm, ||u/|u| − u'/|u'|||² = 2 − 2
//   cos
//                    (a zero code stays zero): compares coders whose codes have different scales
//                    (BCE values are dot products ≈ 1, SC and LLC weights are smaller);
//   support_overlap  the mean over pairs of the Jaccard index |S ∩ S'| / |S ∪ S'| of their
//                    non-zero supports (1 when both codes are zero);
// each averaged over pairs within an image, then over images. Lower msd and higher overlap mean
// a more stable coder (the paper reports SC unstable, LLC stable in support only, BCE stable).
//
//   StabilityOptions options;                    // shift 2 px, patch 16, step 4
//   auto result = measure_stability(images, coders, options);
//   result.per_coder.at("bce").msd;
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "recognition/coder.hpp"
#include "recognition/dense_sift.hpp"

namespace icub::recognition {

struct StabilityOptions {
  int shift = 2;            // grid shift along x in pixels (paper Fig. 5: 2)
  DenseSiftOptions sift{};  // grid of the descriptors (paper Fig. 5: patch 16; step 4 here)
  void check() const;       // throws icub::Error naming the bad field
};

struct CodeStability {
  double msd = 0;              // mean squared difference between paired codes
  double normalized_msd = 0;   // mean squared difference between the unit-norm paired codes
  double support_overlap = 0;  // mean Jaccard index of the paired codes' supports, in [0, 1]
};

struct StabilityResult {
  std::map<std::string, CodeStability> per_coder;  // keyed by Coder::name()
  int images = 0;
  long long pairs = 0;  // descriptor pairs over all images
};

// Stability of two codes (columns of equal height): squared difference and support Jaccard.
CodeStability compare_codes(const Codes& a, Eigen::Index column_a, const Codes& b,
                            Eigen::Index column_b);

// Pairs each descriptor of `shifted` with the descriptor of `reference` at the same grid
// coordinate: returns (reference column, shifted column) pairs.
std::vector<std::pair<int, int>> pair_by_grid(const Descriptors& reference,
                                              const Descriptors& shifted);

// Throws icub::Error if `images` or `coders` is empty or an image is smaller than one patch plus
// the shift.
StabilityResult measure_stability(const std::vector<cv::Mat>& images,
                                  const std::vector<const Coder*>& coders,
                                  const StabilityOptions& options);

}  // namespace icub::recognition
