// MuJoCo cameras as perception camera models: the intrinsics of a model camera at an image size
// and its pose in a simulated state (perception/camera_model.hpp has the pinhole maths).
//
//   CameraIntrinsics k = camera_intrinsics(*model, camera_id, 320, 240);
//   auto pixel = perception::project(k, camera_pose(*data, camera_id), point);
#pragma once

#include <mujoco/mujoco.h>

#include "perception/camera_model.hpp"

namespace icub::sim {

// From the camera's vertical field of view (cam_fovy). Throws on a bad id or size.
perception::CameraIntrinsics camera_intrinsics(const mjModel& model, int camera_id, int width,
                                               int height);
// From cam_xpos / cam_xmat (valid after mj_forward, or mj_kinematics + mj_camlight).
perception::CameraPose camera_pose(const mjData& data, int camera_id);

}  // namespace icub::sim
