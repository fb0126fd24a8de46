// Bayer mosaic of the eye cameras (sim/camera/bayer_mosaic.hpp).
#include "sim/camera/bayer_mosaic.hpp"

#include "common/error.hpp"

namespace icub::sim {

cv::Mat mosaic_rggb(const cv::Mat& bgr) {
  if (bgr.type() != CV_32FC3) throw Error("the mosaic needs a CV_32FC3 image").field("bgr");
  cv::Mat raw(bgr.size(), CV_32F);
  for (int r = 0; r < bgr.rows; ++r) {
    const float* source = bgr.ptr<float>(r);
    float* target = raw.ptr<float>(r);
    for (int c = 0; c < bgr.cols; ++c) target[c] = source[3 * c + rggb_channel(r, c)];
  }
  return raw;
}

cv::Mat demosaic_rggb(const cv::Mat& raw) {
  if (raw.type() != CV_8U && raw.type() != CV_16U)
    throw Error("demosaicing needs a CV_8U or CV_16U mosaic").field("raw");
  if (raw.rows < 2 || raw.cols < 2) throw Error("the mosaic is smaller than 2x2").field("raw");
  cv::Mat bgr;
  cv::demosaicing(raw, bgr, kRggbToBgr);
  return bgr;
}

}  // namespace icub::sim
