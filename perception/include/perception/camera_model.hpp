// Camera model — intrinsics K and the pinhole projection of an ideal camera (the twin's MuJoCo
// eyes; sim/runtime/mujoco_camera.hpp reads them off a model).
//
// MuJoCo 2.2 cameras are ideal pinholes with a vertical field of view `fovy`, square pixels and
// the principal point at the image centre (docs/robot.md#eye-cameras). For a W×H image:
//   fx = fy = H / (2 tan(fovy / 2)),  cx = W / 2,  cy = H / 2,
// with continuous pixel coordinates whose pixel (0,0) has its centre at (0.5, 0.5), u to the
// right and v down. MuJoCo cameras look along their -z axis with +y up, so a point with camera
// coordinates (x, y, z), z < 0, projects to u = cx + fx x / (-z), v = cy - fy y / (-z).
// The renderer uses this for K; gaze and robot-mode boxes use project().
//
//   CameraIntrinsics k = intrinsics_from_fovy(60.0, 320, 240);
//   auto pixel = project(k, pose, point);  // nullopt behind the camera
#pragma once

#include <Eigen/Core>
#include <optional>

namespace icub::perception {

struct CameraIntrinsics {
  int width = 0;                   // [px]
  int height = 0;                  // [px]
  double fx = 0.0;                 // [px]
  double fy = 0.0;                 // [px]
  double cx = 0.0;                 // [px]
  double cy = 0.0;                 // [px]
  Eigen::Matrix3d matrix() const;  // K = [fx 0 cx; 0 fy cy; 0 0 1]
};

// From a vertical field of view in degrees (MuJoCo's cam_fovy). Throws on bad sizes/angles.
CameraIntrinsics intrinsics_from_fovy(double fovy_degrees, int width, int height);

struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // world [m]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: camera x, y, z in world
};

// Pixel of a world point, or nullopt when the point is not in front of the camera.
std::optional<Eigen::Vector2d> project(const CameraIntrinsics& k, const CameraPose& pose,
                                       const Eigen::Vector3d& world_point);
// Unit ray direction in the world through a pixel (continuous coordinates).
Eigen::Vector3d back_project(const CameraIntrinsics& k, const CameraPose& pose,
                             const Eigen::Vector2d& pixel);

}  // namespace icub::perception
