// nearest_moving_blob (nearest_moving_blob.hpp): the motion detector's depth gate.
#include "nearest_moving_blob.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace icub::perception::detail {

std::optional<NearestMovingBlob> nearest_moving_blob(const cv::Mat& labels, const cv::Mat& stats,
                                                     double min_area, const cv::Mat& depth,
                                                     double max_depth_m, double band_m) {
  const size_t count = static_cast<size_t>(stats.rows);
  std::vector<std::vector<float>> depths(count);
  for (int r = 0; r < labels.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    const float* z = depth.ptr<float>(r);
    for (int c = 0; c < labels.cols; ++c)
      if (l[c] > 0 && z[c] > 0.0f) depths[static_cast<size_t>(l[c])].push_back(z[c]);
  }
  constexpr size_t kMinMeasured = 10;  // pixels of a blob with a depth, for its depth to count
  std::vector<double> near(count, -1.0);
  double nearest = max_depth_m;
  size_t winner = 0;
  for (size_t k = 1; k < count; ++k) {
    std::vector<float>& d = depths[k];
    if (d.size() < kMinMeasured) continue;
    // The 10th percentile: the blob's near side, past a few mismatched specks.
    std::nth_element(d.begin(), d.begin() + d.size() / 10, d.end());
    near[k] = d[d.size() / 10];
    if (stats.at<int>(int(k), cv::CC_STAT_AREA) >= min_area && near[k] < nearest)
      nearest = near[k], winner = k;
  }
  if (winner == 0) return std::nullopt;
  std::vector<bool> part(count, false);
  for (size_t k = 1; k < count; ++k) part[k] = near[k] >= 0.0 && near[k] <= nearest + band_m;
  const float limit = float(nearest + band_m);
  int left = labels.cols, top = labels.rows, right = -1, bottom = -1, pixels = 0;
  for (int r = 0; r < labels.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    const float* z = depth.ptr<float>(r);
    for (int c = 0; c < labels.cols; ++c) {
      if (l[c] <= 0 || !part[static_cast<size_t>(l[c])] || !(z[c] > 0.0f && z[c] <= limit))
        continue;
      ++pixels;
      left = std::min(left, c), right = std::max(right, c);
      top = std::min(top, r), bottom = std::max(bottom, r);
    }
  }
  if (pixels == 0) return std::nullopt;
  return NearestMovingBlob{cv::Rect(left, top, right - left + 1, bottom - top + 1), pixels,
                           nearest};
}

}  // namespace icub::perception::detail
