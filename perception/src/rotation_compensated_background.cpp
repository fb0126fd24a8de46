#include "perception/rotation_compensated_background.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"

namespace icub::perception {
namespace {

cv::Matx33d to_cv(const Eigen::Matrix3d& m) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  return out;
}

cv::Matx33d translation(double dx, double dy) {
  return {1, 0, dx, 0, 1, dy, 0, 0, 1};
}

// Bounding box (real-valued) of a view's rectangle mapped by `panorama_from_view`.
cv::Rect2d view_span_real(const cv::Matx33d& panorama_from_view, cv::Size view) {
  const std::array<cv::Point2d, 4> corners = {cv::Point2d(0, 0), cv::Point2d(view.width, 0),
                                              cv::Point2d(view.width, view.height),
                                              cv::Point2d(0, view.height)};
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const cv::Point2d& c : corners) {
    const cv::Vec3d p = panorama_from_view * cv::Vec3d(c.x, c.y, 1.0);
    x0 = std::min(x0, p[0] / p[2]), x1 = std::max(x1, p[0] / p[2]);
    y0 = std::min(y0, p[1] / p[2]), y1 = std::max(y1, p[1] / p[2]);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

// The same, widened to whole pixels.
cv::Rect view_span(const cv::Matx33d& panorama_from_view, cv::Size view) {
  const cv::Rect2d s = view_span_real(panorama_from_view, view);
  return cv::Rect(cv::Point(int(std::floor(s.x)), int(std::floor(s.y))),
                  cv::Point(int(std::ceil(s.x + s.width)), int(std::ceil(s.y + s.height))));
}

}  // namespace

void BackgroundModelOptions::check() const {
  if (margin < 0) throw usage_error("must be ≥ 0", "BackgroundModelOptions.margin");
  if (!(learning_rate > 0.0 && learning_rate <= 1.0))
    throw usage_error("must be in (0, 1]", "BackgroundModelOptions.learning_rate");
  if (absorb_after_frames < 0)
    throw usage_error("must be ≥ 0", "BackgroundModelOptions.absorb_after_frames");
}

RotationCompensatedBackground::RotationCompensatedBackground(BackgroundModelOptions options)
    : options_(options) {
  options_.check();
}

void RotationCompensatedBackground::reset() {
  background_.release();
  background8_.release();
  known_.release();
  last_change_.release();
  frame_ = 0;
}

cv::Matx33d RotationCompensatedBackground::view_from_panorama(const Eigen::Matrix3d& K,
                                                              const Eigen::Matrix3d& R) const {
  const Eigen::Matrix3d view_from_reference =
      K * R.transpose() * reference_ * reference_K_.inverse();
  return to_cv(view_from_reference) * translation(-options_.margin, -options_.margin);
}

void RotationCompensatedBackground::anchor(cv::Size view, const Eigen::Matrix3d& K,
                                           const Eigen::Matrix3d& R) {
  const cv::Size size(view.width + 2 * options_.margin, view.height + 2 * options_.margin);
  if (background_.empty()) {
    background_ = cv::Mat::zeros(size, CV_32F);
    background8_ = cv::Mat::zeros(size, CV_8U);
    known_ = cv::Mat::zeros(size, CV_8U);
    last_change_ = cv::Mat(size, CV_32F, cv::Scalar(-1e9));
  } else {
    // new panorama pixel → view pixel → old panorama pixel; warp the stored background over.
    const cv::Matx33d old_from_view = view_from_panorama(K, R).inv();
    const Eigen::Matrix3d old_reference = reference_, old_K = reference_K_;
    reference_ = R;
    reference_K_ = K;
    const cv::Matx33d old_from_new = old_from_view * view_from_panorama(K, R);
    reference_ = old_reference;
    reference_K_ = old_K;
    cv::Mat background, known;
    const int flags = cv::WARP_INVERSE_MAP;
    cv::warpPerspective(background_, background, old_from_new, size, cv::INTER_LINEAR | flags,
                        cv::BORDER_CONSTANT, 0);
    cv::warpPerspective(known_, known, old_from_new, size, cv::INTER_NEAREST | flags,
                        cv::BORDER_CONSTANT, 0);
    cv::Mat last;
    cv::warpPerspective(last_change_, last, old_from_new, size, cv::INTER_NEAREST | flags,
                        cv::BORDER_CONSTANT, -1e9);
    background_ = background;
    known_ = known;
    last_change_ = last;
    background_.convertTo(background8_, CV_8U);
  }
  reference_ = R;
  reference_K_ = K;
}

cv::Mat RotationCompensatedBackground::predict(cv::Size size, const Eigen::Matrix3d& K,
                                               const Eigen::Matrix3d& R, cv::Mat& known) {
  if (background_.empty()) {
    known = cv::Mat::zeros(size, CV_8U);
    return cv::Mat::zeros(size, CV_8U);
  }
  const cv::Matx33d M = view_from_panorama(K, R);
  cv::Mat expected;
  cv::warpPerspective(background8_, expected, M, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  // Known: usually the whole view (skip the warp); the linear interpolation mixes unknown (zero)
  // pixels in along the edge of the known region, hence the erosion.
  const cv::Rect span = view_span(M.inv(), size);
  const cv::Rect inside = span & cv::Rect(0, 0, known_.cols, known_.rows);
  if (inside == span && cv::countNonZero(known_(span)) == span.area()) {
    known = cv::Mat(size, CV_8U, cv::Scalar(255));
  } else {
    cv::warpPerspective(known_, known, M, size, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    cv::erode(known, known, cv::Mat());
  }
  return expected;
}

void RotationCompensatedBackground::learn(const cv::Mat& grey, const cv::Mat& changed,
                                          const cv::Mat& foreground, const Eigen::Matrix3d& K,
                                          const Eigen::Matrix3d& R) {
  if (grey.empty() || grey.type() != CV_8UC1)
    throw Error("the background model learns 8-bit grey frames")
        .field("RotationCompensatedBackground.learn.grey");
  ++frame_;
  if (background_.empty()) anchor(grey.size(), K, R);
  // The view's span in the panorama; outside it → re-anchor on this view.
  cv::Matx33d M = view_from_panorama(K, R);
  cv::Rect2d span = view_span_real(M.inv(), grey.size());
  const cv::Rect2d panorama(0, 0, background_.cols, background_.rows);
  if ((span & panorama).area() < span.area() - 1e-6) {
    anchor(grey.size(), K, R);
    M = view_from_panorama(K, R);
  }
  const cv::Rect roi =
      view_span(M.inv(), grey.size()) & cv::Rect(0, 0, background_.cols, background_.rows);
  if (roi.empty()) return;
  // Panorama ROI pixel q → panorama pixel q + tl → view pixel.
  const cv::Matx33d view_from_roi = M * translation(roi.x, roi.y);
  const int inverse = cv::WARP_INVERSE_MAP;
  cv::Mat seen, code;
  cv::warpPerspective(grey, seen, view_from_roi, roi.size(), cv::INTER_LINEAR | inverse,
                      cv::BORDER_REPLICATE);
  // The view's masks, coded in one image and moved to the panorama with one nearest warp:
  // 1 = in view, 2 = changed, 4 = foreground.
  cv::Mat view_code(grey.size(), CV_8U, cv::Scalar(1));
  if (!changed.empty()) view_code.setTo(3, changed);
  if (!foreground.empty()) cv::add(view_code, 4, view_code, foreground);
  cv::warpPerspective(view_code, code, view_from_roi, roi.size(), cv::INTER_NEAREST | inverse,
                      cv::BORDER_CONSTANT, 0);
  auto has = [&](int bit) {
    cv::Mat out;
    cv::bitwise_and(code, bit, out);
    return out != 0;
  };
  const cv::Mat valid = code != 0;
  cv::Mat background = background_(roi), known = known_(roi), last = last_change_(roi);
  if (!changed.empty()) last.setTo(double(frame_), has(2));
  cv::Mat learnable = valid & known;
  if (!foreground.empty()) {
    // Foreground is learnt only once it has not changed for absorb_after_frames.
    const cv::Mat stale = last < double(frame_ - options_.absorb_after_frames);
    learnable &= ~has(4) | stale;
  }
  cv::accumulateWeighted(seen, background, options_.learning_rate, learnable);
  cv::Mat unknown_valid = valid & ~known;
  if (cv::countNonZero(unknown_valid) > 0) {
    cv::Mat seen32;
    seen.convertTo(seen32, CV_32F);
    seen32.copyTo(background, unknown_valid);
    known |= valid;
  }
  cv::Mat background8 = background8_(roi);
  background.convertTo(background8, CV_8U);
}

}  // namespace icub::perception
