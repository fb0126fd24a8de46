// View-frustum culling (CameraRendererOptions::cull_outside_view, the generator's render speed-up)
// leaves every image unchanged: the default table-top scene with the robot and its objects,
// rendered by a renderer that culls and one that does not, from the eyes and from free cameras
// that see the robot, look past it, look down, or see only a sliver of the room (narrow and
// wide fields of view, several image sizes) — RGB, depth and segmentation equal to the bit.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <string>

#include "sim/model/robot_fragment.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

double max_difference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 1e9;
  return a.empty() ? 0.0 : cv::norm(a, b, cv::NORM_INF);
}

void expect_same_images(const CameraImage& culled, const CameraImage& full,
                        const std::string& what) {
  EXPECT_FALSE(culled.rgb.empty()) << what;
  EXPECT_EQ(max_difference(culled.rgb, full.rgb), 0.0) << what << " rgb";
  EXPECT_EQ(max_difference(culled.depth, full.depth), 0.0) << what << " depth";
  EXPECT_EQ(max_difference(culled.segmentation, full.segmentation), 0.0) << what << " segmentation";
}

TEST(CameraRendererCulling, ImagesAreTheSameWithAndWithoutCulling) {
  World world(load_scene_spec(default_scene_path()), {.quality = RenderQuality::speed});
  world.step_for(0.1);
  CameraRenderer culling(world);
  CameraRenderer drawing_all(world, {.cull_outside_view = false});
  const RenderRequest all_images{.width = 320, .height = 240, .depth = true, .segmentation = true};

  for (const char* eye : {kLeftEyeCamera, kRightEyeCamera}) {
    expect_same_images(culling.render(eye, all_images), drawing_all.render(eye, all_images), eye);
    RenderRequest small = all_images;
    small.width = 160;
    small.height = 160;  // another aspect ratio: the frustum's width follows the viewport
    expect_same_images(culling.render(eye, small), drawing_all.render(eye, small),
                       std::string(eye) + " 160x160");
  }
  const LookAtCamera cameras[] = {
      {.position = {1.4, 0.3, 1.2}, .target = {0.0, 0.0, 0.8}, .fovy_degrees = 45},    // the robot
      {.position = {0.1, 0.0, 1.0}, .target = {3.0, 0.0, 1.2}, .fovy_degrees = 100},   // wide
      {.position = {0.45, 0.0, 1.6}, .target = {0.45, 0.0, 0.0}, .fovy_degrees = 60},  // down
      {.position = {-0.5, 0.2, 1.1}, .target = {2.0, -0.3, 0.9}, .fovy_degrees = 8},   // sliver
  };
  for (const LookAtCamera& camera : cameras) {
    const std::string what = "look-at fovy " + std::to_string(camera.fovy_degrees);
    expect_same_images(culling.render(camera, all_images), drawing_all.render(camera, all_images),
                       what);
    RenderRequest wide = all_images;
    wide.width = 640;
    wide.height = 360;
    expect_same_images(culling.render(camera, wide), drawing_all.render(camera, wide),
                       what + " 640x360");
  }
  // The robot's hand out of the picture: the hide_robot pass is unchanged too.
  RenderRequest hidden = all_images;
  hidden.hide_robot = true;
  expect_same_images(culling.render(kLeftEyeCamera, hidden),
                     drawing_all.render(kLeftEyeCamera, hidden), "left eye, robot hidden");
}

}  // namespace
}  // namespace icub::sim
