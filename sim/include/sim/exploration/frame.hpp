// Frame — one eye frame of an exploration session with its ground truth — and SessionOutputs,
// what a session renders into its frames (sim/exploration/exploration_session.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "perception/image_box.hpp"
#include "sim/exploration/exploration_mode.hpp"

namespace icub::sim {

// One captured eye frame with its ground truth.
struct Frame {
  int index = 0;   // frame number in the session, from 0
  double t = 0.0;  // simulated seconds since the session started
  ExplorationMode mode = ExplorationMode::human;
  std::string object;              // catalogue name of the object shown
  std::string category, instance;  // from the catalogue
  cv::Mat rgb;                     // CV_8UC3 BGR, left eye, after camera effects
  cv::Mat right_rgb;               // right eye, only with SessionOutputs::right_eye
  cv::Mat depth;                   // CV_32F metres, empty unless requested
  cv::Mat segmentation;            // CV_32S catalogue ids, empty unless requested
  std::optional<perception::ImageBox> box_detected;  // human: motion detector; robot: FK projection
  std::optional<perception::ImageBox>
      box_true;                   // from the segmentation of the object; none if unseen
  double iou = 0.0;               // of the two boxes (0 if either is missing)
  double visible_fraction = 0.0;  // visible object pixels / object pixels without occluders
  std::optional<cv::Point2d> object_centre_px;  // projection of the object's centre (robot-mode
                                                // check); capture_frame always sets it
  cv::Mat crop;                                 // square crop around box_detected; empty if none
  std::optional<perception::ImageBox> crop_window;  // where the crop was taken (in the image)
  // The depth cue's own report (none with the motion cue or without a blob): the blob's centroid
  // and pixel count in the left eye, its box and centroid in the right eye (input pixels).
  std::optional<cv::Point2d> blob_centroid;
  int blob_pixels = 0;
  std::optional<perception::ImageBox> right_box_detected;
  std::optional<cv::Point2d> right_blob_centroid;
  std::map<std::string, double> joints;  // robot joint positions by official name (rad)
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();  // OpenCV axes
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();  // the shown object's pose
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  // The right eye's pose and intrinsics, with SessionOutputs::right_eye.
  Eigen::Isometry3d right_world_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d right_K = Eigen::Matrix3d::Identity();
};

struct SessionOutputs {
  int width = 320, height = 240;  // eye image size
  int crop_side = 0;              // 0: the real app's default for the mode (image_crop.hpp)
  double frame_rate = 20.0;       // frames per simulated second
  bool depth = false, segmentation_image = false;  // keep these images in the Frame
  bool right_eye = false;  // also render the right eye into Frame::right_rgb (transformations)
};

}  // namespace icub::sim
