// RotationCompensatedBackground — a running-average background image for a camera that only
// rotates about its optical centre (the iCub's eyes: perception/motion_detector.hpp), kept in the
// pixel coordinates of a fixed *reference* rotation and a margin around it (a small panorama), so
// that the background of any view is one warp away and resampling never accumulates.
//
// Frame differencing sees only the edges of a plain-coloured object that moves slowly (its
// inside looks the same in both frames); against a background the whole object differs. The
// background learns each seen pixel at `learning_rate` where it is not foreground; a foreground
// pixel is learnt only once it has not changed from frame to frame for `absorb_after_frames`, so
// an object that stands still that long, and the "ghost" an object leaves where it stood when
// the background was first seen, fade into the background, while the inside of a slowly moving
// plain object (unchanged since the object's edge passed) stays foreground for that long.
//
// Pixel coordinates: with H_cur←ref = K R_curᵀ R_ref K⁻¹ (R: world from camera, OpenCV axes; see
// ego_motion_homography; K_ref for K) a reference pixel x_ref is seen at H x_ref; panorama pixel p
// is reference pixel p − (margin, margin). When a view leaves the panorama, the panorama is
// re-anchored on that view (one warp of the stored background).
//
//   RotationCompensatedBackground background({.margin = 80});
//   for (each frame) {
//     cv::Mat known;
//     cv::Mat expected = background.predict(grey.size(), K, R, known);   // empty the first time
//     cv::Mat foreground = ... |grey − expected| > threshold where known ...;
//     background.learn(grey, changed_since_previous_frame, foreground, K, R);
//   }
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace icub::perception {

struct BackgroundModelOptions {
  int margin = 80;               // panorama margin around the reference view (px)
  double learning_rate = 0.25;   // per frame, background pixels
  int absorb_after_frames = 15;  // foreground unchanged this long is learnt (a still object)
  void check() const;            // throws icub::Error (bad_usage) naming the field
};

class RotationCompensatedBackground {
 public:
  explicit RotationCompensatedBackground(BackgroundModelOptions options = {});

  // The background as the camera (K, world-from-camera rotation R) sees it: 8-bit grey of
  // `size`; `known` (8-bit, 255 = the background there has been seen) of the same size. Before
  // the first learn() everything is unknown (the image is zero).
  cv::Mat predict(cv::Size size, const Eigen::Matrix3d& K, const Eigen::Matrix3d& R,
                  cv::Mat& known);

  // Learns an 8-bit grey frame seen with (K, R). `changed` (8-bit, non-zero = the pixel changed
  // since the previous frame) and `foreground` (non-zero = the detector's foreground) may be
  // empty (no change / everything background). Unknown pixels take the frame's value.
  void learn(const cv::Mat& grey, const cv::Mat& changed, const cv::Mat& foreground,
             const Eigen::Matrix3d& K, const Eigen::Matrix3d& R);

  void reset();
  bool empty() const { return background_.empty(); }

 private:
  // Panorama pixel → current-view pixel.
  cv::Matx33d view_from_panorama(const Eigen::Matrix3d& K, const Eigen::Matrix3d& R) const;
  void anchor(cv::Size view, const Eigen::Matrix3d& K, const Eigen::Matrix3d& R);

  BackgroundModelOptions options_;
  Eigen::Matrix3d reference_ = Eigen::Matrix3d::Identity();  // world from reference camera
  Eigen::Matrix3d reference_K_ = Eigen::Matrix3d::Identity();
  cv::Mat background_;   // CV_32F panorama
  cv::Mat background8_;  // its 8-bit copy (what predict warps)
  cv::Mat known_;        // CV_8U panorama, 255 = seen
  cv::Mat last_change_;  // CV_32F panorama: frame number of the pixel's last change
  int frame_ = 0;        // learn() calls since the reset
};

}  // namespace icub::perception
