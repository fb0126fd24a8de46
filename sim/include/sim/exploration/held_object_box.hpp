// Held-object box — the robot-mode "detected" box (paper §2.2): the robot knows where
// the object in its hand is from the forward kinematics of the arm and the grasp, so it projects
// the object's 3-D bounding box through the eye camera instead of detecting anything.
//
// The 8 corners of the catalogue bounding box (object frame: x, y centred, z from 0 at the
// bottom face to size.z, sim/objects/object_catalogue.hpp) are placed at `world_from_object`,
// projected with K and the camera pose (OpenCV axes, as CameraImage::project), and their pixel
// bounding box is shifted by a calibration offset (a fixed per-session error, in pixels) and
// clipped to the image. None when a corner is not in front of the camera or the box lies outside
// the image.
//
//   Eigen::Isometry3d object = hand_pose * grasp.hand_from_object;   // from the kinematics
//   std::optional<ImageBox> box = held_object_box(object, spec.size, frame.K,
//                                                 frame.world_from_camera, {320, 240}, offset);
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>

#include "perception/image_box.hpp"

namespace icub::sim {

// The corners of an object's catalogue bounding box, in the object frame.
std::array<Eigen::Vector3d, 8> bounding_box_corners(const Eigen::Vector3d& size);

std::optional<perception::ImageBox> held_object_box(const Eigen::Isometry3d& world_from_object,
                                                    const Eigen::Vector3d& size,
                                                    const Eigen::Matrix3d& K,
                                                    const Eigen::Isometry3d& world_from_camera,
                                                    cv::Size image_size,
                                                    cv::Point2d calibration_offset = {0.0, 0.0});

// The fixed per-session calibration error: both components Gaussian with std-dev `sigma_px`,
// drawn from `seed` (zero for sigma_px = 0).
cv::Point2d calibration_offset(double sigma_px, std::uint64_t seed);

}  // namespace icub::sim
