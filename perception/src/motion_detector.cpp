#include "perception/motion_detector.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/error.hpp"
#include "nearest_moving_blob.hpp"

namespace icub::perception {
namespace {

Error bad_option(const std::string& message, const std::string& field) {
  return usage_error(message, "MotionDetectorOptions." + field);
}

cv::Mat to_grey(const cv::Mat& image, double blur_sigma) {
  if (image.empty()) throw Error("empty image").field("MotionDetector.update.image");
  if (image.depth() != CV_8U)
    throw Error("the motion detector needs an 8-bit image").field("MotionDetector.update.image");
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else if (image.channels() == 1) {
    grey = image.clone();
  } else {
    throw Error("the motion detector needs a grey, BGR or BGRA image")
        .field("MotionDetector.update.image");
  }
  if (blur_sigma > 0.0) cv::GaussianBlur(grey, grey, cv::Size(0, 0), blur_sigma);
  return grey;
}

cv::Mat disc(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

cv::Mat square(int radius) {
  return cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * radius + 1, 2 * radius + 1));
}

// Zeroes a band of `margin` pixels along the image edge.
void clear_edge(cv::Mat& mask, int margin) {
  if (margin <= 0) return;
  const int rows = mask.rows, cols = mask.cols;
  mask.rowRange(0, std::min(margin, rows)).setTo(0);
  mask.rowRange(std::max(0, rows - margin), rows).setTo(0);
  mask.colRange(0, std::min(margin, cols)).setTo(0);
  mask.colRange(std::max(0, cols - margin), cols).setTo(0);
}

// Takes from `difference` (|image − reference|, 8-bit) what a misregistration of `error_px`
// pixels explains: error_px times the reference's local slope (grey levels per pixel,
// |∂x| + |∂y|), saturating at 0. Flat regions keep their full difference, edges only what a
// shift of error_px cannot produce.
void subtract_misregistration(cv::Mat& difference, const cv::Mat& reference, double error_px) {
  cv::Mat dx, dy;
  cv::Sobel(reference, dx, CV_16S, 1, 0);
  cv::Sobel(reference, dy, CV_16S, 0, 1);
  cv::convertScaleAbs(dx, dx, error_px / 8.0);  // the 3×3 Sobel filter is 8× the slope
  cv::convertScaleAbs(dy, dy, error_px / 8.0);
  cv::subtract(difference, dx, difference);
  cv::subtract(difference, dy, difference);
}

ImageBox blend(const ImageBox& old_box, const ImageBox& new_box, double weight) {
  return {old_box.x + weight * (new_box.x - old_box.x),
          old_box.y + weight * (new_box.y - old_box.y),
          old_box.width + weight * (new_box.width - old_box.width),
          old_box.height + weight * (new_box.height - old_box.height)};
}

}  // namespace

void MotionDetectorOptions::check() const {
  if (!(blur_sigma >= 0.0)) throw bad_option("must be ≥ 0", "blur_sigma");
  if (!(difference_threshold > 0.0 && difference_threshold < 255.0))
    throw bad_option("must be in (0, 255)", "difference_threshold");
  if (border_margin < 0) throw bad_option("must be ≥ 0", "border_margin");
  if (!(registration_error_px >= 0.0 && registration_error_px <= 8.0))
    throw bad_option("must be in [0, 8]", "registration_error_px");
  if (open_radius < 0) throw bad_option("must be ≥ 0", "open_radius");
  if (close_radius < 0) throw bad_option("must be ≥ 0", "close_radius");
  if (!(min_blob_fraction >= 0.0 && min_blob_fraction < 1.0))
    throw bad_option("must be in [0, 1)", "min_blob_fraction");
  if (min_persistence_frames < 1) throw bad_option("must be ≥ 1", "min_persistence_frames");
  if (!(gate_iou >= 0.0 && gate_iou <= 1.0)) throw bad_option("must be in [0, 1]", "gate_iou");
  if (!(gate_centre_fraction >= 0.0)) throw bad_option("must be ≥ 0", "gate_centre_fraction");
  if (max_missed_frames < 0) throw bad_option("must be ≥ 0", "max_missed_frames");
  if (hold_lookback_frames < 0) throw bad_option("must be ≥ 0", "hold_lookback_frames");
  if (takeover_frames < 0) throw bad_option("must be ≥ 0", "takeover_frames");
  if (!(depth_band_m >= 0.0)) throw bad_option("must be ≥ 0", "depth_band_m");
  if (!(max_target_depth_m > 0.0)) throw bad_option("must be > 0", "max_target_depth_m");
  if (!(track_depth_gate_m >= 0.0)) throw bad_option("must be ≥ 0", "track_depth_gate_m");
  if (!(smoothing > 0.0 && smoothing <= 1.0)) throw bad_option("must be in (0, 1]", "smoothing");
  if (!(background_threshold > 0.0 && background_threshold < 255.0))
    throw bad_option("must be in (0, 255)", "background_threshold");
  if (downsample != 1 && downsample != 2 && downsample != 4)
    throw bad_option("must be 1, 2 or 4", "downsample");
  background.check();
}

Eigen::Matrix3d ego_motion_homography(const Eigen::Matrix3d& K,
                                      const Eigen::Matrix3d& world_from_camera_previous,
                                      const Eigen::Matrix3d& world_from_camera_current) {
  // A world direction d is seen along R_prev⁻¹ d before and R_cur⁻¹ d now; R⁻¹ = Rᵀ.
  return K * world_from_camera_current.transpose() * world_from_camera_previous * K.inverse();
}

MotionDetector::MotionDetector(MotionDetectorOptions options)
    : options_(options), background_((options.check(), options.background)) {}

void MotionDetector::reset() {
  previous_grey_.release();
  background_.reset();
  foreground_.release();
  untolerated_departure_.release();
  track_.reset();
  candidate_.reset();
}

std::optional<MotionDetection> MotionDetector::update(const cv::Mat& image,
                                                      const Eigen::Matrix3d& K,
                                                      const Eigen::Matrix3d& world_from_camera,
                                                      const cv::Mat& depth) {
  cv::Mat grey = to_grey(image, options_.blur_sigma);
  // Processing resolution: pyrDown halves the image (pixel centres: x_small = (x + 0.5) / 2 −
  // 0.5), K follows.
  Eigen::Matrix3d k = K;
  for (int level = 1; level < options_.downsample; level *= 2) {
    cv::pyrDown(grey, grey);
    k.row(0) *= 0.5;
    k.row(1) *= 0.5;
    k(0, 2) -= 0.25;
    k(1, 2) -= 0.25;
  }
  std::optional<Blob> blob;
  if (!previous_grey_.empty() && previous_grey_.size() == grey.size()) {
    cv::Mat gate_depth;
    if (options_.depth_band_m > 0.0 && !depth.empty()) {
      if (depth.type() != CV_32F || depth.size() != image.size())
        throw usage_error("the depth map must be CV_32F and of the image's size",
                          "MotionDetector.depth");
      gate_depth = depth;
      if (gate_depth.size() != grey.size())
        cv::resize(depth, gate_depth, grey.size(), 0.0, 0.0, cv::INTER_NEAREST);
    }
    blob = find_blob(grey, k, world_from_camera, gate_depth);
  } else {
    track_.reset();
    candidate_.reset();
    foreground_ = cv::Mat::zeros(grey.size(), CV_8U);
    changed_ = foreground_.clone();
    background_.reset();
  }
  std::optional<MotionDetection> detection = advance_track(blob);
  if (options_.background_model) {
    // Not learnt (until it stands still long enough): the foreground, grown a little.
    cv::Mat protect = foreground_;
    if (!untolerated_departure_.empty()) protect = protect | untolerated_departure_;
    cv::dilate(protect, protect, disc(scaled(2)));
    background_.learn(grey, changed_, protect, k, world_from_camera);
  }
  previous_grey_ = grey;
  previous_rotation_ = world_from_camera;
  return detection;
}

int MotionDetector::scaled(int pixels) const {
  if (pixels <= 0) return 0;
  return std::max(1, int(std::lround(double(pixels) / options_.downsample)));
}

std::optional<MotionDetector::Blob> MotionDetector::find_blob(
    const cv::Mat& grey, const Eigen::Matrix3d& K, const Eigen::Matrix3d& world_from_camera,
    const cv::Mat& depth) {
  const cv::Size size = grey.size();
  // Valid pixels: those that see the inside of the previous frame, minus a margin. The previous
  // frame's rectangle, inset by the margin, maps to a convex quadrilateral under H.
  const int margin = scaled(options_.border_margin);
  const double m = margin;
  std::vector<cv::Point2d> corners = {{m, m},
                                      {size.width - 1 - m, m},
                                      {size.width - 1 - m, size.height - 1 - m},
                                      {m, size.height - 1 - m}};
  cv::Mat warped;
  if (options_.compensate_ego_motion) {
    cv::Mat H;
    cv::eigen2cv(ego_motion_homography(K, previous_rotation_, world_from_camera), H);
    cv::warpPerspective(previous_grey_, warped, H, size, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::perspectiveTransform(std::vector<cv::Point2d>(corners), corners, H);
  } else {
    warped = previous_grey_;
  }
  std::vector<cv::Point> polygon;
  for (const cv::Point2d& c : corners)
    polygon.emplace_back(int(std::lround(c.x)), int(std::lround(c.y)));
  cv::Mat valid = cv::Mat::zeros(size, CV_8U);
  cv::fillConvexPoly(valid, polygon, cv::Scalar(255));
  clear_edge(valid, margin);  // the current frame's own edge margin as well

  cv::Mat difference, moving;
  cv::absdiff(grey, warped, difference);
  cv::threshold(difference, moving, options_.difference_threshold, 255, cv::THRESH_BINARY);
  moving &= valid;
  changed_ = moving.clone();
  if (options_.background_model) {
    // Where the background is known, departing from it is motion; elsewhere the frame difference.
    cv::Mat known;
    const cv::Mat expected = background_.predict(size, K, world_from_camera, known);
    cv::Mat departure;
    cv::absdiff(grey, expected, departure);
    departure.setTo(0, ~known);
    background_difference_ = departure.clone();
    if (options_.registration_error_px > 0.0) {
      // Every departure is kept from the background's learning (an object's rim, which the
      // tolerance hides, must not seep into it); only what misregistration cannot explain is
      // motion.
      cv::threshold(departure, untolerated_departure_, options_.background_threshold, 255,
                    cv::THRESH_BINARY);
      subtract_misregistration(departure, expected,
                               options_.registration_error_px / options_.downsample);
    } else {
      untolerated_departure_.release();
    }
    cv::threshold(departure, departure, options_.background_threshold, 255, cv::THRESH_BINARY);
    moving.setTo(0, known);
    moving |= departure;
    clear_edge(moving, margin);
  }
  if (options_.open_radius > 0)
    cv::morphologyEx(moving, moving, cv::MORPH_OPEN, disc(scaled(options_.open_radius)));
  if (options_.close_radius > 0)
    cv::morphologyEx(moving, moving, cv::MORPH_CLOSE, square(scaled(options_.close_radius)));
  foreground_ = moving;

  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(moving, labels, stats, centroids, 8, CV_32S);
  const double min_area = options_.min_blob_fraction * size.area();
  const double f = options_.downsample;  // back to the input image's pixels
  if (!depth.empty()) {
    const std::optional<detail::NearestMovingBlob> near = detail::nearest_moving_blob(
        labels, stats, min_area, depth, options_.max_target_depth_m, options_.depth_band_m);
    if (!near) return std::nullopt;
    const cv::Rect& r = near->rect;
    return Blob{
        {f * r.x, f * r.y, f * r.width, f * r.height}, int(f * f * near->pixels), near->depth_m};
  }
  int best = 0, best_area = 0;
  for (int label = 1; label < count; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area > best_area) best = label, best_area = area;
  }
  if (best == 0 || best_area < min_area) return std::nullopt;
  return Blob{
      {f * stats.at<int>(best, cv::CC_STAT_LEFT), f * stats.at<int>(best, cv::CC_STAT_TOP),
       f * stats.at<int>(best, cv::CC_STAT_WIDTH), f * stats.at<int>(best, cv::CC_STAT_HEIGHT)},
      int(f * f * best_area)};
}

bool MotionDetector::matches(const ImageBox& track, const ImageBox& blob) const {
  if (iou(track, blob) >= options_.gate_iou) return true;
  const cv::Point2d d = track.centre() - blob.centre();
  const double gate = options_.gate_centre_fraction * std::max(track.width, track.height);
  return std::hypot(d.x, d.y) <= gate;
}

bool MotionDetector::continues(const Track& track, const Blob& blob) const {
  if (!matches(track.box, blob.box)) return false;
  if (options_.track_depth_gate_m <= 0.0 || track.depth_m <= 0.0 || blob.depth_m <= 0.0)
    return true;
  return std::abs(track.depth_m - blob.depth_m) <= options_.track_depth_gate_m;
}

void MotionDetector::hold(Track& track) const {
  // The box from before the blob started to fade (hold_lookback_frames).
  if (++track.missed == 1 && !track.recent.empty()) track.box = track.recent.front();
}

std::optional<MotionDetection> MotionDetector::advance_track(const std::optional<Blob>& blob) {
  const int confirmed_age = options_.min_persistence_frames;
  if (blob && track_ && continues(*track_, *blob)) {
    track_->box = blend(track_->box, blob->box, options_.smoothing);
    track_->depth_m = blob->depth_m;
    ++track_->age;
    track_->missed = 0;
    track_->recent.push_back(track_->box);
    if (int(track_->recent.size()) > options_.hold_lookback_frames + 1) track_->recent.pop_front();
    candidate_.reset();
  } else if (blob && track_ && track_->age >= confirmed_age) {
    // A blob elsewhere: the confirmed track is held, the blob grows as a challenger.
    hold(*track_);
    if (candidate_ && continues(*candidate_, *blob)) {
      candidate_->box = blend(candidate_->box, blob->box, options_.smoothing);
      candidate_->depth_m = blob->depth_m;
      ++candidate_->age;
    } else {
      candidate_ = Track{blob->box, 1, 0, {blob->box}, blob->depth_m};
    }
    if (candidate_->age >= std::max(confirmed_age, options_.takeover_frames) ||
        track_->missed > options_.max_missed_frames) {
      track_ = candidate_;
      candidate_.reset();
    }
  } else if (blob) {
    track_ = Track{blob->box,
                   1,
                   0,
                   {blob->box},
                   blob->depth_m};  // no track, or an unconfirmed one that did not continue
  } else if (track_) {
    hold(*track_);
    if (track_->age < confirmed_age || track_->missed > options_.max_missed_frames) track_.reset();
  }
  if (!track_ || track_->age < confirmed_age) return std::nullopt;

  MotionDetection detection;
  detection.box = track_->box;
  detection.age_frames = track_->age;
  const bool measured = track_->missed == 0;
  detection.blob_pixels = measured && blob ? blob->pixels : 0;
  const double growth = std::min(1.0, double(track_->age) / (2.0 * confirmed_age));
  const double hold = 1.0 - double(track_->missed) / double(options_.max_missed_frames + 1);
  detection.confidence = growth * hold;
  return detection;
}

}  // namespace icub::perception
