#include "model/scene_robot.hpp"

#include "common/error.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/model/robot_fragment.hpp"

namespace icub::sim::detail {

RobotPart robot_part(const RobotSpec& robot) {
  const std::string path = robot.urdf_path.empty() ? default_robot_urdf_path() : robot.urdf_path;
  RobotDescription description;
  try {
    description = load_robot_description(path);
  } catch (Error& e) {
    if (!e.field()) e.field("robot.urdf");
    throw;
  }
  RobotModelOptions options;
  const double default_fx_at_240_rows = options.focal_length_px;
  options.image_width = robot.camera_width;
  options.image_height = robot.camera_height;
  options.focal_length_px =
      robot.camera_fx ? *robot.camera_fx : default_fx_at_240_rows * robot.camera_height / 240.0;
  RobotPart part;
  part.fragment = robot_fragment(description, options);
  part.root_body = description.root_link;
  return part;
}

}  // namespace icub::sim::detail
