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
  const int k = 2 * block_size + 1;
  cv::erode(seen, seen, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
  return seen;
}

// Where the mean horizontal gradient over a matching window reaches `min_texture` grey levels.
cv::Mat textured_region(const cv::Mat& grey_image, int block_size, double min_texture) {
  cv::Mat gx, mean;
  cv::Sobel(grey_image, gx, CV_32F, 1, 0, 3, 0.25);  // 0.25: grey levels per pixel
  gx = cv::abs(gx);
  cv::boxFilter(gx, mean, CV_32F, cv::Size(block_size + 2, block_size + 2));
  return mean >= min_texture;
}

// The median disparity over a mask's pixels (the mask is not empty).
double median_disparity(const cv::Mat& disparity, const cv::Mat& mask) {
  std::vector<float> values;
  for (int r = 0; r < mask.rows; ++r) {
    const std::uint8_t* in = mask.ptr<std::uint8_t>(r);
    const float* d = disparity.ptr<float>(r);
    for (int c = 0; c < mask.cols; ++c)
      if (in[c] != 0) values.push_back(d[c]);
  }
  std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
  return values[values.size() / 2];
}

// A plain-coloured surface gives matches only along its edges. A run of unmatched pixels
// between two matched ones, on a row, takes the farther of the two disparities: inside a plain
// object both ends are the object; beside an object (a region one eye cannot see) the far end
// is the background, so no object grows into it. Runs longer than `max_run`, or open at an end,
// stay unmatched.
void fill_untextured_runs(cv::Mat& disparity, int max_run) {
  for (int r = 0; r < disparity.rows; ++r) {
    float* row = disparity.ptr<float>(r);
    int last_valid = -1;
    for (int c = 0; c < disparity.cols; ++c) {
      if (row[c] <= 0.0f) continue;
      if (last_valid >= 0 && c - last_valid > 1 && c - last_valid - 1 <= max_run) {
        const float fill = std::min(row[last_valid], row[c]);
        for (int k = last_valid + 1; k < c; ++k) row[k] = fill;
      }
      last_valid = c;
    }
  }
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

// The two eyes rectified at the working size: maps back into each eye, the rectified grey
// images, the focal length and baseline, and where both eyes measure.
struct RectifiedPair {
  EyeRectification left_eye, right_eye;
  cv::Mat left, right;  // CV_8U, working size
  double f = 0.0, baseline = 0.0;
  cv::Mat left_seen, right_seen;  // the rectified images' content, shrunk by the window
};

RectifiedPair rectify(const StereoPair& pair, const DisparityBlobberOptions& options, double s) {
  const cv::Size work = options.working_size;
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
                    cv::CALIB_ZERO_DISPARITY);
  // The rectified cameras keep the left eye's focal length with a centred principal point:
  // OpenCV's own choice shrinks the view to keep every source pixel, and degenerates when the
  // eyes verge hard.
  const double f = K1(0, 0), baseline = cv::norm(T);
  if (!(R1.at<double>(0, 0) > 0.5 && R2.at<double>(0, 0) > 0.5 && baseline > 0.0))
    throw usage_error(
        "the eyes' relative pose cannot be rectified (the left eye must be left "
        "of the right one, their axes within 60°)",
        "StereoPair");
  if (!(-P2.at<double>(0, 3) > 0.0))
    throw usage_error("the left eye is not to the left of the right eye", "StereoPair");
  const cv::Matx33d Kn(f, 0.0, (work.width - 1) / 2.0, 0.0, f, (work.height - 1) / 2.0, 0.0, 0.0,
                       1.0);
  P1 = cv::Mat(
      cv::Matx34d(Kn(0, 0), 0.0, Kn(0, 2), 0.0, 0.0, Kn(1, 1), Kn(1, 2), 0.0, 0.0, 0.0, 1.0, 0.0));
  P2 = cv::Mat(cv::Matx34d(Kn(0, 0), 0.0, Kn(0, 2), -f * baseline, 0.0, Kn(1, 1), Kn(1, 2), 0.0,
                           0.0, 0.0, 1.0, 0.0));
  RectifiedPair rectified;
  rectified.left_eye = eye_rectification(K1, R1, P1, work);
  rectified.right_eye = eye_rectification(K2, R2, P2, work);
  rectified.f = f;
  rectified.baseline = baseline;

  cv::remap(grey(pair.left, work), rectified.left, rectified.left_eye.map1, rectified.left_eye.map2,
            cv::INTER_LINEAR);
  cv::remap(grey(pair.right, work), rectified.right, rectified.right_eye.map1,
            rectified.right_eye.map2, cv::INTER_LINEAR);
  rectified.left_seen = seen_region(rectified.left_eye, work, options.block_size);
  rectified.right_seen = seen_region(rectified.right_eye, work, options.block_size);
  return rectified;
}

// The disparity map (CV_32F working pixels, < 0 where nothing was measured).
cv::Mat measure(const RectifiedPair& rectified, cv::StereoSGBM& matcher,
                const DisparityBlobberOptions& options) {
  const cv::Size work = options.working_size;
  cv::Mat left_rect, right_rect;
  // SGBM leaves the first num_disparities columns unmatched: the images are padded on the left
  // so the whole view is measured (a match into the right eye's padding is dropped below).
  const int pad = options.num_disparities;
  cv::copyMakeBorder(rectified.left, left_rect, 0, 0, pad, 0, cv::BORDER_REPLICATE);
  cv::copyMakeBorder(rectified.right, right_rect, 0, 0, pad, 0, cv::BORDER_REPLICATE);
  cv::Mat padded;
  matcher.compute(left_rect, right_rect, padded);
  cv::Mat fixed = padded.colRange(pad, padded.cols).clone();
  // Rectification turns the verging eyes' images, leaving blank corners: matches there, or into
  // the right eye's blank corners, are not measurements; nor is a left pixel whose far matches
  // (small disparities) fall outside the right eye's view, since its true match may be one.
  // Nor is a match of a window without horizontal texture (a blank wall, the void above the
  // room): any shift fits it equally well.
  const cv::Mat textured = textured_region(left_rect.colRange(pad, left_rect.cols),
                                           options.block_size, options.min_texture);
  for (int r = 0; r < fixed.rows; ++r) {
    short* row = fixed.ptr<short>(r);
    const std::uint8_t* has_texture = textured.ptr<std::uint8_t>(r);
    const std::uint8_t* in_left = rectified.left_seen.ptr<std::uint8_t>(r);
    const std::uint8_t* in_right = rectified.right_seen.ptr<std::uint8_t>(r);
    for (int c = 0; c < fixed.cols; ++c) {
      if (row[c] <= 0) continue;
      const int match = c - (row[c] + int(kDisparityScale) / 2) / int(kDisparityScale);
      if (in_left[c] == 0 || has_texture[c] == 0 || in_right[c] == 0 || match < 0 ||
          in_right[match] == 0)
        row[c] = -1;
    }
  }
  cv::Mat disparity;
  fixed.convertTo(disparity, CV_32F, 1.0 / kDisparityScale);
  // A median removes the specks and streaks that mismatches on repetitive texture leave.
  cv::medianBlur(disparity, disparity, 5);
  fill_untextured_runs(disparity, work.width / 4);
  return disparity;
}

// Depth (m) per pixel of the left eye at the input size, 0 where nothing was measured.
cv::Mat left_eye_depth(const cv::Mat& disparity, const RectifiedPair& rectified, cv::Size input) {
  cv::Mat in_eye;
  cv::warpPerspective(disparity, in_eye, cv::Mat(rectified.left_eye.rectified_to_eye),
                      disparity.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(-1.0));
  cv::Mat depth(in_eye.size(), CV_32F, cv::Scalar(0.0f));
  const float fb = float(rectified.f * rectified.baseline);
  for (int r = 0; r < in_eye.rows; ++r) {
    const float* d = in_eye.ptr<float>(r);
    float* z = depth.ptr<float>(r);
    for (int c = 0; c < in_eye.cols; ++c)
      if (d[c] > 0.0f) z[c] = fb / d[c];
  }
  if (depth.size() == input) return depth;
  cv::Mat scaled;
  cv::resize(depth, scaled, input, 0.0, 0.0, cv::INTER_NEAREST);
  return scaled;
}

// The closest blob's pixels (CV_8U mask, working size), its centroid and pixel count; an empty
// mask when there is none.
struct BlobMask {
  cv::Mat mask;
  cv::Point2d centroid;
  int pixels = 0;
};

BlobMask closest_blob(const cv::Mat& disparity, const RectifiedPair& rectified,
                      const DisparityBlobberOptions& options) {
  const cv::Size work = options.working_size;
  // The nearest depth that holds a blob: from the near end of the disparity histogram, the
  // depth with `near_count` pixels nearer; if no component of the foreground within the depth
  // band is big enough (specks of mismatches), the count doubles and the depth moves back.
  const int bins = options.num_disparities * int(kDisparityScale);
  std::vector<int> histogram(std::size_t(bins), 0);
  int valid = 0;
  for (int r = 0; r < disparity.rows; ++r) {
    const float* row = disparity.ptr<float>(r);
    for (int c = 0; c < disparity.cols; ++c) {
      if (row[c] <= 0.0f) continue;
      ++histogram[std::size_t(std::min(int(row[c] * kDisparityScale), bins - 1))];
      ++valid;
    }
  }
  const int min_pixels =
      std::max(1, int(std::ceil(options.min_blob_fraction * work.width * work.height)));
  if (valid < min_pixels) return {};
  const double far_disparity = rectified.f * rectified.baseline / options.max_depth_m;
  // The foreground nearer than `threshold` (a disparity), opened, in connected components.
  cv::Mat labels, stats, centroids;
  const auto components = [&](double threshold) {
    cv::Mat mask = disparity >= threshold;
    if (options.open_radius > 0) {
      const int k = 2 * options.open_radius + 1;
      cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                       cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
    }
    return cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  };
  const auto area = [&](int label) { return stats.at<int>(label, cv::CC_STAT_AREA); };
  const auto band_threshold = [&](double disparity) {
    return rectified.f * rectified.baseline /
           (rectified.f * rectified.baseline / disparity + options.depth_band_m);
  };
  // Mismatches gather along the edge of the measured view (the matcher's paths start there with
  // no context): a blob touching that edge is taken only when no other one is found.
  const cv::Mat measured = rectified.left_seen & rectified.right_seen;
  cv::Mat inner;
  const int edge = 2 * options.block_size + 1;
  cv::erode(measured, inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(edge, edge)));
  const cv::Mat edge_band = measured & ~inner;
  const auto touching_edge = [&](int n) {
    std::vector<char> touching(std::size_t(n), 0);
    for (int r = 0; r < labels.rows; ++r) {
      const int* row = labels.ptr<int>(r);
      const std::uint8_t* band = edge_band.ptr<std::uint8_t>(r);
      for (int c = 0; c < labels.cols; ++c)
        if (band[c] != 0) touching[std::size_t(row[c])] = 1;
    }
    return touching;
  };
  // Candidates: the components found as Z_near moves back, up to two depth bands behind the
  // first one found; the largest wins (a speck of mismatches in front of the object is smaller).
  int best = 0;
  cv::Mat best_mask;
  for (int pass = 0; pass < 2 && best == 0; ++pass) {
    double first_depth = 0.0;
    int best_area = 0;
    for (long near_count = min_pixels / 4; near_count <= valid; near_count *= 2) {
      long seen = 0;
      int near_bin = bins - 1;
      for (; near_bin > 0; --near_bin) {
        seen += histogram[std::size_t(near_bin)];
        if (seen >= near_count) break;
      }
      const double near_disparity = near_bin / kDisparityScale;
      if (near_disparity <= far_disparity) break;
      const double near_depth = rectified.f * rectified.baseline / near_disparity;
      if (best != 0 && near_depth > first_depth + 2.0 * options.depth_band_m) break;
      const int n = components(band_threshold(near_disparity));
      const std::vector<char> touching = touching_edge(n);
      int found = 0;
      for (int i = 1; i < n; ++i)
        if (area(i) >= min_pixels && (pass == 1 || !touching[std::size_t(i)]) &&
            (found == 0 || area(i) > area(found)))
          found = i;
      if (found == 0) continue;
      if (best == 0) first_depth = near_depth;
      if (area(found) > best_area) {
        best = found;
        best_area = area(found);
        best_mask = labels == found;
      }
    }
  }
  if (best == 0) return {};
  // Mismatched specks nearer than the object can set the band too near, cutting the object: the
  // band is set again behind the blob's own median depth, and the blob is the component of that
  // foreground that holds most of the first one.
  const cv::Mat& first = best_mask;
  const int n = components(band_threshold(median_disparity(disparity, first)));
  std::vector<int> overlap(std::size_t(n), 0);
  for (int r = 0; r < labels.rows; ++r) {
    const int* row = labels.ptr<int>(r);
    const std::uint8_t* in_first = first.ptr<std::uint8_t>(r);
    for (int c = 0; c < labels.cols; ++c)
      if (in_first[c] != 0) ++overlap[std::size_t(row[c])];
  }
  best = 0;
  for (int i = 1; i < n; ++i)
    if (overlap[std::size_t(i)] > overlap[std::size_t(best)]) best = i;
  if (best == 0) return {};

  BlobMask blob;
  blob.mask = labels == best;
  blob.centroid = cv::Point2d(centroids.at<double>(best, 0), centroids.at<double>(best, 1));
  blob.pixels = area(best);
  return blob;
}

// Rectifies the pair and measures it: the disparity map and the left eye's depth (`input` the
// eyes' image size). Returns the rectified pair, which the blob is found in.
RectifiedPair measure_pair(const StereoPair& pair, cv::Size input,
                           const DisparityBlobberOptions& options, cv::StereoSGBM& matcher,
                           cv::Mat& disparity, cv::Mat& left_depth) {
  RectifiedPair rectified =
      rectify(pair, options, double(input.width) / options.working_size.width);
  disparity = measure(rectified, matcher, options);
  left_depth = left_eye_depth(disparity, rectified, input);
  return rectified;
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
  if (uniqueness_ratio < 0 || uniqueness_ratio > 100)
    throw bad("uniqueness_ratio", "must be 0..100 (percent)");
  if (block_size < 1 || block_size % 2 == 0 || block_size > 21)
    throw bad("block_size", "must be odd, 1..21");
  if (!(depth_band_m > 0.0 && depth_band_m < 5.0)) throw bad("depth_band_m", "must be in (0, 5) m");
  if (!(min_blob_fraction > 0.0 && min_blob_fraction < 1.0))
    throw bad("min_blob_fraction", "must be in (0, 1)");
  if (open_radius < 0 || open_radius > 10) throw bad("open_radius", "must be 0..10");
  if (!(min_texture >= 0.0 && min_texture < 255.0)) throw bad("min_texture", "must be in [0, 255)");
  if (!(max_depth_m > 0.0)) throw bad("max_depth_m", "must be positive");
}

DisparityBlobber::DisparityBlobber(DisparityBlobberOptions options) : options_(options) {
  options_.check();
  const int b = options_.block_size;
  matcher_ = cv::StereoSGBM::create(0, options_.num_disparities, b, 8 * b * b, 32 * b * b,
                                    /*disp12MaxDiff=*/1, /*preFilterCap=*/31,
                                    options_.uniqueness_ratio, /*speckleWindowSize=*/100,
                                    /*speckleRange=*/2, cv::StereoSGBM::MODE_SGBM_3WAY);
}

void DisparityBlobber::measure_depth(const StereoPair& pair) {
  measure_pair(pair, checked_input(pair), options_, *matcher_, last_disparity_, last_left_depth_);
}

cv::Size DisparityBlobber::checked_input(const StereoPair& pair) const {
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
  return input;
}

std::optional<DisparityBlob> DisparityBlobber::detect(const StereoPair& pair) {
  const cv::Size input = checked_input(pair);
  const double s = double(input.width) / options_.working_size.width;
  const RectifiedPair rectified =
      measure_pair(pair, input, options_, *matcher_, last_disparity_, last_left_depth_);
  const BlobMask found = closest_blob(last_disparity_, rectified, options_);
  if (found.mask.empty()) return std::nullopt;
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(found.mask, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<cv::Point> outline;
  for (const auto& o : outlines) outline.insert(outline.end(), o.begin(), o.end());
  const double disparity = median_disparity(last_disparity_, found.mask);

  DisparityBlob blob;
  blob.disparity_px = disparity;
  blob.depth_m = rectified.f * rectified.baseline / disparity;
  blob.pixels = int(std::lround(found.pixels * s * s));
  const EyeRectification& left_eye = rectified.left_eye;
  const EyeRectification& right_eye = rectified.right_eye;
  const cv::Point2d centre = found.centroid;
  blob.box = scaled(mapped_box(outline, left_eye.rectified_to_eye, 0.0), s, input);
  blob.centroid = scaled_centroid(left_eye.rectified_to_eye, centre, 0.0, s);
  blob.right_box = scaled(mapped_box(outline, right_eye.rectified_to_eye, disparity), s, input);
  blob.right_centroid = scaled_centroid(right_eye.rectified_to_eye, centre, disparity, s);
  if (blob.box.area() <= 0.0) return std::nullopt;
  return blob;
}

}  // namespace icub::perception
