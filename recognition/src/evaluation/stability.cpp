// Code stability under a grid shift (see stability.hpp).
#include "recognition/stability.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "common/error.hpp"

namespace icub::recognition {

void StabilityOptions::check() const {
  if (shift < 0) throw usage_error("grid shift must be ≥ 0 pixels", "StabilityOptions.shift");
  sift.check();
}

CodeStability compare_codes(const Codes& a, Eigen::Index column_a, const Codes& b,
                            Eigen::Index column_b) {
  // Merge the two sorted sparse columns.
  Codes::InnerIterator i(a, column_a);
  Codes::InnerIterator j(b, column_b);
  double norm_a = 0, norm_b = 0, dot = 0;
  int both = 0;
  int either = 0;
  while (i || j) {
    if (i && (!j || i.row() < j.row())) {
      norm_a += double(i.value()) * i.value();
      ++either;
      ++i;
    } else if (j && (!i || j.row() < i.row())) {
      norm_b += double(j.value()) * j.value();
      ++either;
      ++j;
    } else {
      norm_a += double(i.value()) * i.value();
      norm_b += double(j.value()) * j.value();
      dot += double(i.value()) * j.value();
      ++both;
      ++either;
      ++i;
      ++j;
    }
  }
  CodeStability result;
  result.msd = std::max(0.0, norm_a + norm_b - 2 * dot);
  const double unit_a = norm_a > 0 ? 1.0 : 0.0, unit_b = norm_b > 0 ? 1.0 : 0.0;
  const double cosine = norm_a > 0 && norm_b > 0 ? dot / std::sqrt(norm_a * norm_b) : 0.0;
  result.normalized_msd = std::max(0.0, unit_a + unit_b - 2 * cosine);
  result.support_overlap = either == 0 ? 1.0 : double(both) / either;
  return result;
}

std::vector<std::pair<int, int>> pair_by_grid(const Descriptors& reference,
                                              const Descriptors& shifted) {
  std::map<std::tuple<int, int, int>, int> where;
  for (int c = 0; c < reference.count(); ++c) {
    const Keypoint& k = reference.keypoints[c];
    where[{k.scale_index, k.grid_y, k.grid_x}] = c;
  }
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(shifted.count());
  for (int c = 0; c < shifted.count(); ++c) {
    const Keypoint& k = shifted.keypoints[c];
    const auto found = where.find({k.scale_index, k.grid_y, k.grid_x});
    if (found != where.end()) pairs.emplace_back(found->second, c);
  }
  return pairs;
}

StabilityResult measure_stability(const std::vector<cv::Mat>& images,
                                  const std::vector<const Coder*>& coders,
                                  const StabilityOptions& options) {
  options.check();
  if (images.empty()) throw usage_error("no images to measure stability on", "images");
  if (coders.empty()) throw usage_error("no coders to measure", "coders");
  const DenseSift sift(options.sift);
  StabilityResult result;
  for (const Coder* coder : coders) result.per_coder[coder->name()] = {};
  for (const cv::Mat& image : images) {
    const Descriptors reference = sift.compute(image);
    const Descriptors shifted = sift.compute_shifted(image, options.shift, 0);
    const auto pairs = pair_by_grid(reference, shifted);
    if (pairs.empty()) throw Error("no descriptor pairs for an image").field("images");
    result.pairs += static_cast<long long>(pairs.size());
    for (const Coder* coder : coders) {
      const Codes a = coder->encode(reference.values);
      const Codes b = coder->encode(shifted.values);
      CodeStability sum;
      for (const auto& [ca, cb] : pairs) {
        const CodeStability pair = compare_codes(a, ca, b, cb);
        sum.msd += pair.msd;
        sum.normalized_msd += pair.normalized_msd;
        sum.support_overlap += pair.support_overlap;
      }
      CodeStability& total = result.per_coder[coder->name()];
      total.msd += sum.msd / pairs.size();
      total.normalized_msd += sum.normalized_msd / pairs.size();
      total.support_overlap += sum.support_overlap / pairs.size();
    }
    ++result.images;
  }
  for (auto& [name, total] : result.per_coder) {
    total.msd /= result.images;
    total.normalized_msd /= result.images;
    total.support_overlap /= result.images;
  }
  return result;
}

}  // namespace icub::recognition
