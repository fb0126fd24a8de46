// Hand crop box — the robot-mode "detected" box (paper §2.2): the robot knows where its hand is
// from the forward kinematics of the arm, so its recognition app crops a fixed square around the
// hand's projection into the eye image instead of detecting anything. Where the object sits in
// the hand it does not know: the object lies off the crop's centre by its offset from the palm,
// as on the real robot (docs/exploration.md#robot-mode-the-object-in-the-icubs-hand).
//
//   const Eigen::Vector3d hand = robot.palm_pose(data, Side::right).position;
//   std::optional<ImageBox> box = hand_crop_box(hand, frame.K, frame.world_from_camera,
//                                               {320, 240}, 160, offset);
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>

#include "perception/image_box.hpp"

namespace icub::sim {

// A square of `side` pixels centred on `hand` (a world point) projected with K and the camera
// pose (OpenCV axes, as CameraImage::project) and shifted by `calibration_offset` (a fixed
// per-session error, in pixels). Not clipped: the crop shifts it into the image. None when the
// hand is not in front of the camera or its projection falls outside the image.
std::optional<perception::ImageBox> hand_crop_box(const Eigen::Vector3d& hand,
                                                  const Eigen::Matrix3d& K,
                                                  const Eigen::Isometry3d& world_from_camera,
                                                  cv::Size image_size, int side,
                                                  cv::Point2d calibration_offset = {0.0, 0.0});

// The fixed per-session calibration error: both components Gaussian with std-dev `sigma_px`,
// drawn from `seed` (zero for sigma_px = 0).
cv::Point2d calibration_offset(double sigma_px, std::uint64_t seed);

}  // namespace icub::sim
