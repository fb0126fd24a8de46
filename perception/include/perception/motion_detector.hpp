// MotionDetector — the twin's model of the iCub's independent-motion detector (human mode,
// paper §2.2; the robot's detector tracks optical-flow nodes and reports a blob that persists for
// at least 3 frames, docs/robot.md#the-robots-own-recognition-apps). It finds the
// object a demonstrator waves in front of the robot while the robot's own head and eyes move.
//
// Per frame:
//  1. Ego-motion compensation. The camera rotation is known from the kinematics, so the previous
//     frame is warped into the current one with the rotation-only homography
//         x_cur ~ H x_prev,   H = K R_cur⁻¹ R_prev K⁻¹
//     where R is the world-from-camera rotation (a camera-frame direction d_c is the world
//     direction R d_c), the camera frame is OpenCV's (x right, y down, z along the optical axis)
//     and x are homogeneous pixel coordinates (K = [fx 0 cx; 0 fy cy; 0 0 1]). Pure rotation
//     about the optical centre is exact; the iCub's eyes also translate a little when the neck
//     turns, which leaves a small parallax residual that the threshold absorbs.
//  2. A residual image: the absolute grey-level difference between the current frame and the
//     warped previous one. Pixels that the warp brought in from outside the previous image, plus
//     a margin, are ignored. (Dense optical flow is slower and its smoothed field spills over the
//     background, docs/tuning.md#motion-residual.)
//  2b. Optionally (`background_model`, what human mode uses) the departure from a running-average
//     background kept in rotation-compensated coordinates
//     (perception/rotation_compensated_background.hpp), less what a small misregistration
//     explains at the background's edges (`registration_error_px`), decides wherever that
//     background is known:
//     frame differencing sees only the edges of a plain-coloured object that moves slowly, the
//     background the whole object. Foreground that has not changed for
//     `background.absorb_after_frames` is learnt (a still object fades, and so does the "ghost" of
//     where it stood when the background first saw it).
//  3. Threshold, morphological opening (specks) and closing with a square (joins the blob),
//     connected components, the largest component above a minimum area; or, given a depth map
//     (`depth_band_m`, what human mode uses), the nearest one cut to a depth band behind its
//     near side.
//  4. Tracking: a blob must be matched (IoU or centre gating, and within `track_depth_gate_m`
//     in depth) on `min_persistence_frames` consecutive frames before a box is reported; the
//     reported box is exponentially smoothed; a confirmed track survives `max_missed_frames`
//     frames without a blob (the object paused), reporting the box it had
//     `hold_lookback_frames` before it was lost, with decaying confidence; a blob elsewhere
//     takes it over after `takeover_frames`.
//
//   MotionDetector detector;                       // MotionDetectorOptions defaults
//   for (each frame) {
//     std::optional<MotionDetection> d = detector.update(bgr, K, world_from_camera);
//     if (d) crop = crop_square(bgr, d->box, 80).image;
//   }
//
// The detector is per-sequence state (not thread-safe); the options are an immutable value.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <opencv2/core.hpp>
#include <optional>

#include "perception/image_box.hpp"
#include "perception/rotation_compensated_background.hpp"

namespace icub::perception {

struct MotionDetectorOptions {
  bool compensate_ego_motion = true;  // warp the previous frame with the camera rotation
  // The detector works on the image shrunk by this factor (1, 2 or 4; Gaussian pyramid); the
  // radii and margins below stay in input pixels, boxes are reported in input pixels.
  int downsample = 1;
  double blur_sigma = 1.0;             // Gaussian pre-blur of the grey frames (px); 0 = none
  double difference_threshold = 24.0;  // grey levels (0–255) of change that count as motion
  int border_margin = 3;  // px removed from the warp's valid region (and the image edge)
  int open_radius = 1;    // opening radius (px) removing isolated residual pixels
  int close_radius = 5;   // closing (square of side 2r+1, px) joining the blob's fragments
  double min_blob_fraction = 0.002;   // smallest blob, as a fraction of the image area
  int min_persistence_frames = 3;     // consecutive matched frames before a box is reported
  double gate_iou = 0.1;              // a blob continues the track when IoU ≥ this ...
  double gate_centre_fraction = 0.5;  // ... or its centre is within this × track box size
  int max_missed_frames = 10;         // frames a confirmed track is held without a blob
  // Frames a blob elsewhere must persist to take a confirmed track over (at least
  // min_persistence_frames): an object's pause must not hand the gaze to a passer-by.
  int takeover_frames = 0;
  // Depth gate (`depth_band_m` > 0 and a depth map given to update): of the moving blobs whose
  // near side (10th percentile of their measured depths) is closer than `max_target_depth_m`,
  // the nearest is the target, joined by the blobs whose near side lies within the band, and
  // its box holds only their pixels within `depth_band_m` behind it: the held object and the
  // hand, not the arm going back from them nor a person walking past further away
  // (docs/exploration.md#the-motion-cues-box).
  double depth_band_m = 0.0;
  double max_target_depth_m = 1.5;
  // With the depth gate, a blob continues a track only within this depth of the track's last
  // one: the demonstrator's torso behind a paused object is a challenger, not the object.
  // 0 = boxes only.
  double track_depth_gate_m = 0.0;
  // The box held when the blob is lost is the one measured this many frames before: an object
  // that stops fades into the background model over a few frames, its blob shrinking first.
  int hold_lookback_frames = 0;
  double smoothing = 0.6;  // weight of the new blob in the reported box (1 = none)
  // Background subtraction against a rotation-compensated running average of past frames
  // (perception/rotation_compensated_background.hpp): the whole of a plain object differs from it,
  // not only its edges. Where the background is not known yet, frame differencing decides.
  bool background_model = false;
  double background_threshold = 24.0;  // grey levels from the background that count as motion
  // The warped background sits up to this many px off the frame at edges (resampled by two
  // warps, of an aliased render): a departure counts only beyond this times the
  // background's local slope, so a cluttered room's edges are not motion while flat regions
  // keep their full sensitivity. Departures below that still keep the background from learning
  // the pixel. 0 = plain |frame − background|.
  double registration_error_px = 0.0;
  BackgroundModelOptions background;

  // Throws icub::Error (kind bad_usage) naming the first bad field.
  void check() const;
};

struct MotionDetection {
  ImageBox box;             // smoothed box of the tracked blob (pixels)
  double confidence = 0.0;  // in (0, 1]: grows with the track's age, decays while it is held
  int blob_pixels = 0;      // foreground pixels of this frame's blob (0 while held)
  int age_frames = 0;       // matched frames of the track so far
};

// H = K R_cur⁻¹ R_prev K⁻¹ (see above): maps previous-frame pixels to current-frame pixels.
Eigen::Matrix3d ego_motion_homography(const Eigen::Matrix3d& K,
                                      const Eigen::Matrix3d& world_from_camera_previous,
                                      const Eigen::Matrix3d& world_from_camera_current);

class MotionDetector {
 public:
  explicit MotionDetector(MotionDetectorOptions options = {});

  // One frame: 8-bit BGR (or grey) image, the intrinsics K and the world-from-camera rotation of
  // this frame. The first frame (and a frame whose size differs from the previous one) only
  // primes the detector. Throws icub::Error for an empty or non-8-bit image.
  // `depth` (optional, CV_32F metres per input pixel, 0 = unknown; e.g. the stereo depth of
  // DisparityBlobber::last_left_depth) turns on the depth gate when `depth_band_m` > 0.
  std::optional<MotionDetection> update(const cv::Mat& image, const Eigen::Matrix3d& K,
                                        const Eigen::Matrix3d& world_from_camera,
                                        const cv::Mat& depth = cv::Mat());

  // Forgets the previous frame and the track (a new sequence).
  void reset();

  // The cleaned foreground mask of the last update (8-bit, 255 = moving), for pictures/debug.
  const cv::Mat& foreground() const { return foreground_; }
  // |frame − background| of the last update where the background is known (background_model).
  const cv::Mat& background_difference() const { return background_difference_; }
  const MotionDetectorOptions& options() const { return options_; }

 private:
  struct Track {
    ImageBox box;
    int age = 0;
    int missed = 0;
    std::deque<ImageBox> recent;  // the last hold_lookback_frames + 1 measured boxes
    double depth_m = 0.0;         // the last blob's near depth (depth gate), 0 = unknown
  };
  struct Blob {
    ImageBox box;
    int pixels = 0;
    double depth_m = 0.0;  // near depth (depth gate), 0 = unknown
  };
  // The blob continues the track: boxes match and, with depths known, they are within
  // track_depth_gate_m.
  bool continues(const Track& track, const Blob& blob) const;

  std::optional<Blob> find_blob(const cv::Mat& grey, const Eigen::Matrix3d& K,
                                const Eigen::Matrix3d& world_from_camera, const cv::Mat& depth);
  int scaled(int pixels) const;  // input pixels → processing pixels (≥ 1 unless 0)
  bool matches(const ImageBox& track, const ImageBox& blob) const;
  std::optional<MotionDetection> advance_track(const std::optional<Blob>& blob);
  void hold(Track& track) const;  // one more frame without the track's blob

  MotionDetectorOptions options_;
  RotationCompensatedBackground background_;
  cv::Mat previous_grey_;
  Eigen::Matrix3d previous_rotation_ = Eigen::Matrix3d::Identity();
  cv::Mat foreground_;
  cv::Mat background_difference_;
  cv::Mat untolerated_departure_;  // departure > threshold before the registration tolerance
  cv::Mat changed_;             // pixels that changed since the previous frame (frame differencing)
  std::optional<Track> track_;  // the track being reported (or growing)
  std::optional<Track> candidate_;  // a new blob challenging a confirmed track
};

}  // namespace icub::perception
