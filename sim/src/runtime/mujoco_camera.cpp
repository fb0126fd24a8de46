#include "sim/runtime/mujoco_camera.hpp"

#include "common/error.hpp"

namespace icub::sim {

perception::CameraIntrinsics camera_intrinsics(const mjModel& model, int camera_id, int width,
                                               int height) {
  if (camera_id < 0 || camera_id >= model.ncam)
    throw usage_error("camera id out of range", "camera id");
  return perception::intrinsics_from_fovy(model.cam_fovy[camera_id], width, height);
}

perception::CameraPose camera_pose(const mjData& data, int camera_id) {
  perception::CameraPose pose;
  const mjtNum* p = data.cam_xpos + 3 * camera_id;
  const mjtNum* r = data.cam_xmat + 9 * camera_id;
  pose.position = {p[0], p[1], p[2]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) pose.rotation(i, j) = r[3 * i + j];
  return pose;
}

}  // namespace icub::sim
