// Bayer mosaic — the colour filter array of the eye cameras' CCD: RGGB, i.e. the 2×2 cell at
// every even row and column is R G over G B (row 0: R G R G …, row 1: G B G B …).
//
// OpenCV names its Bayer codes after the second row's second and third pixels, so an RGGB
// sensor is demosaiced with COLOR_BayerBG2BGR (tests/sim/camera/bayer_mosaic_test.cpp checks it
// on a synthetic pattern).
//
//   cv::Mat raw = mosaic_rggb(linear_bgr);        // CV_32F, one filter colour per pixel
//   cv::Mat bgr = demosaic_rggb(raw16);           // CV_16UC3 (bilinear), same size
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace icub::sim {

// The OpenCV demosaicing code of an RGGB sensor.
inline constexpr int kRggbToBgr = cv::COLOR_BayerBG2BGR;

// The filter colour of pixel (row, col) as a BGR channel index: 2 red, 1 green, 0 blue.
inline int rggb_channel(int row, int col) {
  return (row & 1) == 0 ? ((col & 1) == 0 ? 2 : 1) : ((col & 1) == 0 ? 1 : 0);
}

// One channel per pixel, the one its filter passes, from a CV_32FC3 BGR image (CV_32F result).
cv::Mat mosaic_rggb(const cv::Mat& bgr);

// Bilinear demosaicing of an RGGB mosaic (CV_8U or CV_16U) into BGR of the same depth.
cv::Mat demosaic_rggb(const cv::Mat& raw);

}  // namespace icub::sim
