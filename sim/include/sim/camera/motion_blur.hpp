// Motion blur — a camera exposure as the average, in linear light, of renders ("sub-frames") at
// kinematic states interpolated between the previous frame's and the current one.
//
// A frame's exposure ends at the frame and lasts the shutter time, a fraction of the frame
// interval: the sub-frames sit evenly over the last `fraction` of the way from the previous
// state to the current one, the current render being the last. How many: from how far the image
// moves during the exposure (the shown object, and the background as the eye turns): one render
// under half a pixel, else enough that the image moves at most `subframe_spacing_px` between two
// sub-frames, up to `max_subframes`.
//
//   const double moved = fraction * image_motion_px(before, now, focal_px);
//   const int n = subframe_count(moved, options);
//   cv::Mat light = render_exposure(world, renderer, "left_eye", current_light, previous,
//                                   fraction, n);
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {

struct MotionBlurOptions {
  double single_render_below_px = 0.5;  // motion during the exposure that needs no sub-frames
  double subframe_spacing_px = 1.0;     // the most the image moves between two sub-frames
  int max_subframes = 6;                // renders per exposure at most (speed)
  void check() const;                   // throws icub::Error naming the bad field
};

// What one eye saw of the shown object at one moment.
struct ViewSample {
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();  // OpenCV axes
  Eigen::Vector3d object_centre = Eigen::Vector3d::Zero();              // world frame, m
  Eigen::Quaterniond object_rotation = Eigen::Quaterniond::Identity();
  double object_radius = 0.0;  // m, half the object's largest extent
};

// The pose of a model camera (OpenCV axes) from the world's current positions.
Eigen::Isometry3d camera_pose(const World& world, const std::string& camera);

// Pixels the image moves between two samples through a lens of `focal_px`: the larger of the
// background's shift as the camera turns and the shown object's (its centre's projection and
// its turning about it). Objects behind the camera count as the background alone.
double image_motion_px(const ViewSample& before, const ViewSample& now, double focal_px);

int subframe_count(double motion_during_exposure_px, const MotionBlurOptions& options);

// The state at s ∈ [0, 1] from a (0) to b (1): hinge and slide coordinates and positions
// linearly, the rotations of free and ball joints and of mocap bodies by slerp.
KinematicState interpolate_state(const mjModel& model, const KinematicState& a,
                                 const KinematicState& b, double s);

// The light (CV_32FC3, linear) of `camera` over the exposure: `current_light`, the render at
// the world's current state, averaged with subframes − 1 RGB renders of width×height at the
// states 1 − fraction·k/(subframes − 1) of the way from `previous`, k = 1 … subframes − 1. The
// world is back at its current state afterwards.
cv::Mat render_exposure(World& world, CameraRenderer& renderer, const std::string& camera,
                        const cv::Mat& current_light, const KinematicState& previous,
                        double fraction, int subframes);

}  // namespace icub::sim
