// DisparityBlobber — the depth cue of the iCub's acquisitions: the closest blob in the disparity
// map of the two eyes (docs/datasets.md#depth-tracking). An object that turns in place, or is
// held still, is invisible to a motion detector but is still the closest thing in view.
//
// Per stereo pair:
//  1. Both eye images are shrunk to the tracker's working size (320×240, as the real module ran)
//     and rectified with the eyes' actual relative pose (they verge, so their rows do not match
//     until rectified): cv::stereoRectify on the pinhole intrinsics, zero disparity at infinity.
//  2. Semi-global block matching (OpenCV's StereoSGBM, 3-way) gives the disparity d; depth is
//     Z = f·B / d with the rectified focal length f and the baseline B. Matches are dropped in
//     the rectified images' blank corners and where a window has no horizontal texture; a
//     median drops specks, and a gap on a row between two matches takes the farther of the two
//     (the inside of a plain-coloured object, whose edges alone match).
//  3. The nearest depth Z_near has a few pixels nearer than it (a quarter of the smallest blob);
//     the foreground is every pixel within `depth_band_m` behind Z_near, opened to drop specks;
//     its largest connected component is the blob. Mismatches make small near specks: when no
//     component is big enough, Z_near moves back until one is (twice the pixels nearer). A
//     component touching the edge of the measured view (where mismatches gather) is taken only
//     if there is no other; the band is then set again behind the blob's median depth.
//  4. The blob's outline is mapped back through the rectification into the left eye's own
//     pixels, then scaled up to the input size: box, centroid and pixel count are reported at the
//     input resolution (at 640×480: the working size's values doubled, so coordinates are even
//     and counts are multiples of 4, as in the released logs). The right eye's box is the same
//     outline shifted by the blob's disparity and mapped into the right eye.
//
//   DisparityBlobber blobber;
//   std::optional<DisparityBlob> blob = blobber.detect({left, right, K_left, K_right,
//                                                       world_from_left, world_from_right});
//
// Pixel coordinates follow perception/image_box.hpp (pixel (0,0) spans [0,1)²) and K follows
// perception/camera_model.hpp (cx = W/2 for a centred principal point). Each call stands alone;
// the object keeps only its matcher and the last disparity map (one per session, not shared
// between threads).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <optional>

#include "perception/image_box.hpp"

namespace icub::perception {

// The two eye images of one instant with their geometry (camera axes: x right, y down, z along
// the optical axis).
struct StereoPair {
  cv::Mat left, right;  // CV_8UC3 BGR or CV_8UC1, the same size
  Eigen::Matrix3d K_left = Eigen::Matrix3d::Identity(), K_right = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d world_from_left = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_right = Eigen::Isometry3d::Identity();
};

struct DisparityBlobberOptions {
  cv::Size working_size{320, 240};  // the tracker's resolution; the input must be a multiple
  int num_disparities = 64;         // search range (multiple of 16): depths ≥ ~0.23 m at 320×240
  int block_size = 5;               // SGBM matching window (odd)
  // SGBM: the best match's cost must beat the second best by this many percent (repetitive
  // texture has near-equal matches at several disparities).
  int uniqueness_ratio = 15;
  double depth_band_m = 0.12;        // foreground: within this much behind the nearest depth
  double min_blob_fraction = 0.002;  // smallest blob, as a fraction of the working image
  int open_radius = 1;               // opening of the foreground mask (working pixels)
  // Windows whose mean horizontal gradient is below this (grey levels per pixel) are not matched.
  // Above the camera's noise: a plain surface's noise alone passes at 1, and the matcher's
  // smoothing then carries a near object's disparity into it (docs/tuning.md#depth-cue-texture).
  double min_texture = 3.0;
  double max_depth_m = 2.5;  // nothing farther counts as a target
  void check() const;        // throws icub::Error (bad_usage) naming the field
};

struct DisparityBlob {
  ImageBox box;                // left eye, input pixels
  cv::Point2d centroid;        // left eye, input pixels
  int pixels = 0;              // blob area in input pixels (working pixels × scale²)
  ImageBox right_box;          // the blob in the right eye, input pixels
  cv::Point2d right_centroid;  // right eye, input pixels
  double depth_m = 0.0;        // median depth of the blob along the rectified optical axis
  double disparity_px = 0.0;   // median disparity at the working size
};

class DisparityBlobber {
 public:
  explicit DisparityBlobber(DisparityBlobberOptions options = {});
  // Throws icub::Error (bad_usage) for empty or mismatched images, or an input size that is
  // not a whole multiple of the working size.
  std::optional<DisparityBlob> detect(const StereoPair& pair);
  // Only the disparity map and the left-eye depth (last_disparity, last_left_depth) of the pair,
  // as detect computes them, without looking for the blob: the motion detector's depth gate.
  void measure_depth(const StereoPair& pair);
  // The disparity map of the last detect (CV_32F working pixels, < 0 where invalid), for
  // debugging pictures.
  const cv::Mat& last_disparity() const { return last_disparity_; }
  // Depth (m, CV_32F) per left-eye pixel at the input size from the last detect, 0 where nothing
  // was measured: the motion detector's depth gate (perception/motion_detector.hpp).
  const cv::Mat& last_left_depth() const { return last_left_depth_; }
  const DisparityBlobberOptions& options() const { return options_; }

 private:
  cv::Size checked_input(const StereoPair& pair) const;  // the input size, checked
  DisparityBlobberOptions options_;
  cv::Ptr<cv::StereoSGBM> matcher_;
  cv::Mat last_disparity_, last_left_depth_;
};

}  // namespace icub::perception
