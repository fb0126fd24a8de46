// View-frustum culling (CameraRendererOptions::cull_outside_view, the generator's render speed-up)
// leaves every image unchanged: the default table-top scene with the robot and its objects,
// rendered by a renderer that culls and one that does not, from the eyes and from free cameras
// that see the robot, look past it, look down, or see only a sliver of the room (narrow and
// wide fields of view, several image sizes) — RGB, depth and segmentation equal to the bit.
// The segmentation pass's distance cut (RenderRequest::segmentation_max_distance_m) keeps every
// label whose surface is nearer than the cut and draws less beyond it.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "sim/model/robot_fragment.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/objects/object_catalogue.hpp"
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

TEST(CameraRendererCulling, SegmentationDistanceCutKeepsTheNearLabels) {
  World world(load_scene_spec(lab_scene_path()), {.quality = RenderQuality::speed});
  world.step_for(0.1);
  CameraRenderer renderer(world);
  const RenderRequest full{.width = 320, .height = 240, .depth = true, .segmentation = true};
  // From above the robot's head, across the table into the lab.
  const LookAtCamera camera{
      .position = {-0.1, 0.0, 1.3}, .target = {1.5, 0.0, 0.7}, .fovy_degrees = 70};
  const CameraImage all = renderer.render(camera, full);
  const Eigen::Vector3d eye = all.world_from_camera.translation();
  // The cut just past the nearest object (0.88 m from the camera; the others 0.90–1.01 m).
  std::string object;
  double nearest = 1e9;
  for (const std::string& name : world.object_names()) {
    const double distance = (world.object_pose(name).position - eye).norm();
    if (distance < nearest) {
      nearest = distance;
      object = name;
    }
  }
  const double cut = nearest + 0.02;
  RenderRequest near_only = full;
  near_only.segmentation_max_distance_m = cut;
  const CameraImage cut_image = renderer.render(camera, near_only);
  ASSERT_EQ(cut_image.segmentation.size(), all.segmentation.size());

  const Eigen::Matrix3d K_inverse = all.K.inverse();
  int near_pixels = 0, near_differ = 0;
  for (int r = 0; r < all.segmentation.rows; ++r) {
    for (int c = 0; c < all.segmentation.cols; ++c) {
      const Eigen::Vector3d ray = K_inverse * Eigen::Vector3d(c + 0.5, r + 0.5, 1.0);
      const double distance = all.depth.at<float>(r, c) * ray.norm();
      const bool same = all.segmentation.at<int>(r, c) == cut_image.segmentation.at<int>(r, c);
      if (distance < cut - 0.01) {
        ++near_pixels;
        near_differ += !same;
      }
    }
  }
  EXPECT_GT(near_pixels, 500) << "the nearest object and the table in front of it";
  EXPECT_EQ(near_differ, 0) << "labels nearer than the cut must not change";
  // The object's own pixels are all nearer than the cut.
  const int id = world.object(object).segmentation_id;
  EXPECT_GT(cv::countNonZero(all.segmentation == id), 100);
  EXPECT_EQ(cv::countNonZero(all.segmentation == id),
            cv::countNonZero(cut_image.segmentation == id));
  // A cut short of the object leaves it (and every other object) out of the pass.
  near_only.segmentation_max_distance_m = nearest - 0.3;
  const CameraImage short_cut = renderer.render(camera, near_only);
  EXPECT_EQ(cv::countNonZero(short_cut.segmentation >= segmentation_id::first_object), 0);
  EXPECT_EQ(short_cut.rgb.size(), all.rgb.size()) << "the colour pass is not cut";
  EXPECT_EQ(cv::norm(short_cut.rgb, all.rgb, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace icub::sim
