// CameraRenderer's RenderRequest::hide_robot and ::rgb (the robot-mode visible-fraction pass):
// hiding the robot removes exactly the robot's pixels, revealing what stands behind it, and a
// segmentation-only request skips the colour image.
#include <gtest/gtest.h>

#include "sim/objects/object_catalogue.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

TEST(CameraRendererHideRobot, RemovesTheRobotPixelsOnly) {
  World world(load_scene_spec(default_scene_path()));
  CameraRenderer renderer(world);
  // From across the table, looking at the robot's chest: the robot is in front of the wall.
  const LookAtCamera camera{{1.2, 0.0, 1.0}, {0.0, 0.0, 0.85}, 45.0};
  RenderRequest request{.width = 160, .height = 120, .segmentation = true};
  const CameraImage shown = renderer.render(camera, request);
  request.hide_robot = true;
  const CameraImage hidden = renderer.render(camera, request);
  request.rgb = false;
  const CameraImage segmentation_only = renderer.render(camera, request);

  int robot_shown = 0, robot_hidden = 0, others = 0, others_kept = 0;
  for (int r = 0; r < shown.segmentation.rows; ++r)
    for (int c = 0; c < shown.segmentation.cols; ++c) {
      const int a = shown.segmentation.at<int>(r, c), b = hidden.segmentation.at<int>(r, c);
      robot_shown += a == segmentation_id::robot;
      robot_hidden += b == segmentation_id::robot;
      if (a != segmentation_id::robot) {
        ++others;
        others_kept += a == b;
      }
    }
  EXPECT_GT(robot_shown, 500);  // the robot fills part of the view
  EXPECT_EQ(robot_hidden, 0);
  EXPECT_EQ(others_kept, others);  // nothing else changes
  // The colour image changes where the robot was.
  EXPECT_GT(cv::norm(shown.rgb, hidden.rgb, cv::NORM_L1), 0.0);
  EXPECT_TRUE(segmentation_only.rgb.empty());
  EXPECT_EQ(cv::norm(segmentation_only.segmentation, hidden.segmentation, cv::NORM_INF), 0.0);
  EXPECT_TRUE(segmentation_only.K.isApprox(hidden.K));
}

}  // namespace
}  // namespace icub::sim
