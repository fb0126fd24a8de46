#include "perception/disparity_blobber.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/error.hpp"

namespace icub::perception {
namespace {

// SGBM's fixed-point disparities carry 4 fractional bits.
constexpr double kDisparityScale = 16.0;

// Our K (pixel (0,0) spans [0,1)²) at the working size, in OpenCV's convention (pixel centres on
// integers).
cv::Matx33d opencv_intrinsics(const Eigen::Matrix3d& K, double scale) {
  return {K(0, 0) / scale,
          K(0, 1) / scale,
          K(0, 2) / scale - 0.5,
          0.0,
          K(1, 1) / scale,
          K(1, 2) / scale - 0.5,
          0.0,
          0.0,
          1.0};
}

cv::Mat grey(const cv::Mat& image, cv::Size size) {
  cv::Mat g;
  if (image.channels() == 3)
    cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  else
    g = image;
  if (g.size() == size) return g;
  cv::Mat small;
  cv::resize(g, small, size, 0.0, 0.0, cv::INTER_AREA);
  return small;
}

// The rectification of one eye: its maps and the homography from rectified pixels back to the
// eye's own (OpenCV-convention) pixels.
struct EyeRectification {
  cv::Mat map1, map2;
  cv::Matx33d rectified_to_eye;
};

EyeRectification eye_rectification(const cv::Matx33d& K, const cv::Mat& R, const cv::Mat& P,
                                   cv::Size size) {
  EyeRectification eye;
  cv::initUndistortRectifyMap(K, cv::noArray(), R, P, size, CV_16SC2, eye.map1, eye.map2);
  const cv::Matx33d Kr = cv::Mat(P.colRange(0, 3));
  eye.rectified_to_eye = K * cv::Matx33d(R).t() * Kr.inv();
  return eye;
}

// Where a rectified eye image shows the eye's pixels (not the blank fill), shrunk by the matching
// window.
cv::Mat seen_region(const EyeRectification& eye, cv::Size size, int block_size) {
  cv::Mat seen;
  cv::remap(cv::Mat(size, CV_8U, cv::Scalar(255)), seen, eye.map1, eye.map2, cv::INTER_NEAREST,
            cv::BORDER_CONSTANT, cv::Scalar(0));
  const int k = block_size + 2;
  cv::erode(seen, seen, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
  return seen;
}

cv::Point2d apply(const cv::Matx33d& H, double x, double y) {
  const cv::Vec3d p = H * cv::Vec3d(x, y, 1.0);
  return {p[0] / p[2], p[1] / p[2]};
}

// Box (our convention, working pixels, rounded to whole working pixels) of the mapped pixel
// centres of an outline.
ImageBox mapped_box(const std::vector<cv::Point>& outline, const cv::Matx33d& H, double shift_x) {
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (const cv::Point& p : outline) {
    const cv::Point2d q = apply(H, p.x - shift_x, p.y);
    x0 = std::min(x0, q.x);
    y0 = std::min(y0, q.y);
    x1 = std::max(x1, q.x);
    y1 = std::max(y1, q.y);
  }
  // A pixel centre c (OpenCV) spans [c, c+1) in our coordinates.
  const double left = std::round(x0), top = std::round(y0);
  return {left, top, std::round(x1 + 1.0) - left, std::round(y1 + 1.0) - top};
}

ImageBox scaled(const ImageBox& box, double s, cv::Size limit) {
  ImageBox b{box.x * s, box.y * s, box.width * s, box.height * s};
  const double x0 = std::clamp(b.x, 0.0, double(limit.width));
  const double y0 = std::clamp(b.y, 0.0, double(limit.height));
  const double x1 = std::clamp(b.x + b.width, 0.0, double(limit.width));
  const double y1 = std::clamp(b.y + b.height, 0.0, double(limit.height));
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Point2d scaled_centroid(const cv::Matx33d& H, cv::Point2d c, double shift_x, double s) {
  const cv::Point2d q = apply(H, c.x - shift_x, c.y);
  // Whole working pixels (our convention), then the input scale: as the real tracker's values.
  return {std::round(q.x + 0.5) * s, std::round(q.y + 0.5) * s};
}

}  // namespace

void DisparityBlobberOptions::check() const {
  const auto bad = [](const char* field, const char* why) {
    return usage_error(why, std::string("DisparityBlobberOptions.") + field);
  };
  if (working_size.width < 32 || working_size.height < 32)
    throw bad("working_size", "must be at least 32×32");
  if (num_disparities < 16 || num_disparities % 16 != 0 || num_disparities >= working_size.width)
    throw bad("num_disparities", "must be a positive multiple of 16 below the working width");
  if (block_size < 1 || block_size % 2 == 0 || block_size > 21)
    throw bad("block_size", "must be odd, 1..21");
  if (!(near_percentile > 0.5 && near_percentile <= 1.0))
    throw bad("near_percentile", "must be in (0.5, 1]");
  if (!(depth_band_m > 0.0 && depth_band_m < 5.0)) throw bad("depth_band_m", "must be in (0, 5) m");
  if (!(min_blob_fraction > 0.0 && min_blob_fraction < 1.0))
    throw bad("min_blob_fraction", "must be in (0, 1)");
  if (open_radius < 0 || open_radius > 10) throw bad("open_radius", "must be 0..10");
  if (!(max_depth_m > 0.0)) throw bad("max_depth_m", "must be positive");
}

DisparityBlobber::DisparityBlobber(DisparityBlobberOptions options) : options_(options) {
  options_.check();
  const int b = options_.block_size;
  matcher_ = cv::StereoSGBM::create(0, options_.num_disparities, b, 8 * b * b, 32 * b * b,
                                    /*disp12MaxDiff=*/1, /*preFilterCap=*/31,
                                    /*uniquenessRatio=*/15, /*speckleWindowSize=*/100,
                                    /*speckleRange=*/2, cv::StereoSGBM::MODE_SGBM_3WAY);
}

std::optional<DisparityBlob> DisparityBlobber::detect(const StereoPair& pair) {
  if (pair.left.empty() || pair.right.empty())
    throw usage_error("both eye images are needed", "StereoPair");
  if (pair.left.size() != pair.right.size())
    throw usage_error("the eye images differ in size", "StereoPair");
  const cv::Size input = pair.left.size(), work = options_.working_size;
  if (input.width % work.width != 0 || input.width / work.width != input.height / work.height ||
      input.height % work.height != 0)
    throw usage_error("the image size " + std::to_string(input.width) + "×" +
                          std::to_string(input.height) +
                          " is not a whole multiple of the working size " +
                          std::to_string(work.width) + "×" + std::to_string(work.height),
                      "StereoPair.left");
  const double s = double(input.width) / work.width;

  // x_right = R x_left + T, camera axes.
  const Eigen::Isometry3d right_from_left = pair.world_from_right.inverse() * pair.world_from_left;
  cv::Matx33d R;
  cv::Vec3d T;
  for (int r = 0; r < 3; ++r) {
    T[r] = right_from_left.translation()(r);
    for (int c = 0; c < 3; ++c) R(r, c) = right_from_left.linear()(r, c);
  }
  const cv::Matx33d K1 = opencv_intrinsics(pair.K_left, s), K2 = opencv_intrinsics(pair.K_right, s);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K1, cv::noArray(), K2, cv::noArray(), work, R, T, R1, R2, P1, P2, Q,
                    cv::CALIB_ZERO_DISPARITY, /*alpha=*/1.0);
  const double f = P1.at<double>(0, 0);
  const double baseline = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
  if (!(baseline > 0.0))
    throw usage_error("the left eye is not to the left of the right eye", "StereoPair");
  const EyeRectification left_eye = eye_rectification(K1, R1, P1, work);
  const EyeRectification right_eye = eye_rectification(K2, R2, P2, work);

  cv::Mat left_rect, right_rect;
  cv::remap(grey(pair.left, work), left_rect, left_eye.map1, left_eye.map2, cv::INTER_LINEAR);
  cv::remap(grey(pair.right, work), right_rect, right_eye.map1, right_eye.map2, cv::INTER_LINEAR);
  cv::Mat fixed;
  matcher_->compute(left_rect, right_rect, fixed);
  // Rectification turns the verging eyes' images, leaving blank corners: matches there, or into
  // the right eye's blank corners, are not measurements.
  const cv::Mat left_seen = seen_region(left_eye, work, options_.block_size);
  const cv::Mat right_seen = seen_region(right_eye, work, options_.block_size);
  for (int r = 0; r < fixed.rows; ++r) {
    short* row = fixed.ptr<short>(r);
    const std::uint8_t* in_left = left_seen.ptr<std::uint8_t>(r);
    const std::uint8_t* in_right = right_seen.ptr<std::uint8_t>(r);
    for (int c = 0; c < fixed.cols; ++c) {
      if (row[c] <= 0) continue;
      const int match = c - (row[c] + int(kDisparityScale) / 2) / int(kDisparityScale);
      if (in_left[c] == 0 || match < 0 || in_right[match] == 0) row[c] = -1;
    }
  }
  fixed.convertTo(last_disparity_, CV_32F, 1.0 / kDisparityScale);

  // The nearest depth: a high percentile of the valid disparities, from a histogram.
  const int bins = options_.num_disparities * int(kDisparityScale);
  std::vector<int> histogram(std::size_t(bins), 0);
  int valid = 0;
  for (int r = 0; r < fixed.rows; ++r) {
    const short* row = fixed.ptr<short>(r);
    for (int c = 0; c < fixed.cols; ++c) {
      if (row[c] <= 0) continue;
      ++histogram[std::size_t(std::min(int(row[c]), bins - 1))];
      ++valid;
    }
  }
  const int min_pixels =
      std::max(1, int(std::ceil(options_.min_blob_fraction * work.width * work.height)));
  if (valid < min_pixels) return std::nullopt;
  const long above = std::lround((1.0 - options_.near_percentile) * valid);
  long seen = 0;
  int near_bin = bins - 1;
  for (; near_bin > 0; --near_bin) {
    seen += histogram[std::size_t(near_bin)];
    if (seen > above) break;
  }
  const double near_disparity = near_bin / kDisparityScale;
  if (near_disparity <= 0.0) return std::nullopt;
  const double near_depth = f * baseline / near_disparity;
  if (near_depth > options_.max_depth_m) return std::nullopt;
  const double threshold = f * baseline / (near_depth + options_.depth_band_m);

  cv::Mat mask = last_disparity_ >= threshold;
  if (options_.open_radius > 0) {
    const int k = 2 * options_.open_radius + 1;
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area > best_area) best = i, best_area = area;
  }
  if (best == 0 || best_area < min_pixels) return std::nullopt;

  const cv::Mat component = labels == best;
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(component, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<cv::Point> outline;
  for (const auto& o : outlines) outline.insert(outline.end(), o.begin(), o.end());
  std::vector<float> values;
  values.reserve(std::size_t(best_area));
  for (int r = 0; r < labels.rows; ++r) {
    const int* row = labels.ptr<int>(r);
    const float* d = last_disparity_.ptr<float>(r);
    for (int c = 0; c < labels.cols; ++c)
      if (row[c] == best) values.push_back(d[c]);
  }
  std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
  const double disparity = values[values.size() / 2];

  DisparityBlob blob;
  blob.disparity_px = disparity;
  blob.depth_m = f * baseline / disparity;
  blob.pixels = int(std::lround(best_area * s * s));
  const cv::Point2d centre(centroids.at<double>(best, 0), centroids.at<double>(best, 1));
  blob.box = scaled(mapped_box(outline, left_eye.rectified_to_eye, 0.0), s, input);
  blob.centroid = scaled_centroid(left_eye.rectified_to_eye, centre, 0.0, s);
  blob.right_box = scaled(mapped_box(outline, right_eye.rectified_to_eye, disparity), s, input);
  blob.right_centroid = scaled_centroid(right_eye.rectified_to_eye, centre, disparity, s);
  if (blob.box.area() <= 0.0) return std::nullopt;
  return blob;
}

}  // namespace icub::perception
