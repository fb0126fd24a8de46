// The motion detector's depth gate (perception/motion_detector.hpp, `depth_band_m`): of the
// moving blobs, the nearest one, cut to its pixels within a band behind its near side. Private
// to the perception library.
#pragma once

#include <opencv2/core.hpp>
#include <optional>

namespace icub::perception::detail {

struct NearestMovingBlob {
  cv::Rect rect;       // processing pixels
  int pixels = 0;      // moving pixels within the band
  double depth_m = 0;  // the blob's near side (10th percentile of its measured depths)
};

// `labels`/`stats`: connected components of the moving pixels (cv::connectedComponentsWithStats);
// `depth`: CV_32F metres of the same size, 0 where unknown. Blobs of at least `min_area` pixels
// with a near side closer than `max_depth_m` compete; the nearest wins, and every blob whose near
// side lies within `band_m` of it joins it (a plain object's outline and the fingers in front of
// it come apart when its inside looks like the background). None: no blob qualifies.
std::optional<NearestMovingBlob> nearest_moving_blob(const cv::Mat& labels, const cv::Mat& stats,
                                                     double min_area, const cv::Mat& depth,
                                                     double max_depth_m, double band_m);

}  // namespace icub::perception::detail
