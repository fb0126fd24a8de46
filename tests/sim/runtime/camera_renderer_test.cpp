// CameraRenderer: projection against K, depth in metres, segmentation ids, determinism, quality.
#include "sim/runtime/camera_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "sim/model/scene_builder.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

constexpr double kTableTop = 0.6;
constexpr double kMarkerRadius = 0.012;
constexpr int kFirstMarkerId = 1000;  // above every catalogue id

struct Marker {
  Eigen::Vector3d centre;
  int id;
};

// Table-only scene (no robot, no catalogue objects) with small spheres at known points, each
// labelled with its own segmentation id, and a fixed camera "test_eye" (fovy 50°) looking at them.
std::unique_ptr<World> marker_world(const std::vector<Marker>& markers,
                                    RenderQuality quality = RenderQuality::speed) {
  SceneSpec spec;
  spec.robot.enabled = false;
  BuiltScene built = build_scene(spec, {.quality = quality});
  std::ostringstream body;
  const char* colours[] = {"1 0 0 1", "0 1 0 1", "0 0 1 1", "1 1 0 1", "1 0 1 1", "0 1 1 1"};
  for (size_t i = 0; i < markers.size(); ++i) {
    const Eigen::Vector3d& c = markers[i].centre;
    body << "<body name=\"marker_" << i << "\" pos=\"" << c.x() << ' ' << c.y() << ' ' << c.z()
         << "\"><geom type=\"sphere\" size=\"" << kMarkerRadius << "\" rgba=\"" << colours[i % 6]
         << "\" contype=\"0\" conaffinity=\"0\"/></body>\n";
    built.labels.push_back({"marker_" + std::to_string(i), markers[i].id});
  }
  // Camera at (0, 0.05, 1.0) looking at (0.45, 0, 0.6): xyaxes from the look direction.
  const Eigen::Vector3d eye(0.0, 0.05, 1.0);
  const Eigen::Vector3d forward = (Eigen::Vector3d(0.45, 0.0, 0.6) - eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  body << "<camera name=\"test_eye\" fovy=\"50\" pos=\"" << eye.transpose() << "\" xyaxes=\""
       << right.transpose() << ' ' << up.transpose() << "\"/>\n";
  built.fragment.worldbody += body.str();
  return std::make_unique<World>(std::move(built));
}

std::vector<Marker> table_markers() {
  return {{{0.40, 0.00, kTableTop + kMarkerRadius}, kFirstMarkerId},
          {{0.55, 0.15, kTableTop + kMarkerRadius}, kFirstMarkerId + 1},
          {{0.35, -0.20, kTableTop + kMarkerRadius}, kFirstMarkerId + 2},
          {{0.60, -0.05, kTableTop + 0.10}, kFirstMarkerId + 3}};
}

struct Blob {
  Eigen::Vector2d centroid;  // pixel-centre convention of camera_renderer.hpp: +0.5
  int area = 0;
};

Blob blob_of(const cv::Mat& segmentation, int id) {
  Blob blob;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int r = 0; r < segmentation.rows; ++r) {
    for (int c = 0; c < segmentation.cols; ++c) {
      if (segmentation.at<int>(r, c) == id) {
        sum += Eigen::Vector2d(c + 0.5, r + 0.5);
        ++blob.area;
      }
    }
  }
  if (blob.area > 0) blob.centroid = sum / blob.area;
  return blob;
}

void expect_markers_project_through_K(const CameraImage& image,
                                      const std::vector<Marker>& markers) {
  for (const Marker& marker : markers) {
    const Blob blob = blob_of(image.segmentation, marker.id);
    ASSERT_GT(blob.area, 10) << "marker " << marker.id << " not visible";
    const Eigen::Vector2d expected = image.project(marker.centre);
    EXPECT_LT((blob.centroid - expected).norm(), 1.0)
        << "marker " << marker.id << " at " << blob.centroid.transpose() << ", K says "
        << expected.transpose();
    // Area: a sphere of radius r at depth Z covers about π (f r / Z)² pixels.
    const double depth = (image.world_from_camera.inverse() * marker.centre).z();
    const double expected_area = M_PI * std::pow(image.K(0, 0) * kMarkerRadius / depth, 2);
    EXPECT_NEAR(blob.area, expected_area, 0.15 * expected_area + 4) << "marker " << marker.id;
  }
}

TEST(CameraRenderer, FixedCameraProjectsMarkersThroughK) {
  const auto markers = table_markers();
  auto world = marker_world(markers);
  CameraRenderer renderer(*world);
  const CameraImage image =
      renderer.render("test_eye", {.width = 320, .height = 240, .segmentation = true});
  // fovy 50° at 240 rows: fy = 120 / tan(25°).
  EXPECT_NEAR(image.K(1, 1), 120.0 / std::tan(25.0 * M_PI / 180.0), 1e-3);
  EXPECT_DOUBLE_EQ(image.K(0, 0), image.K(1, 1));
  EXPECT_DOUBLE_EQ(image.K(0, 2), 160.0);
  EXPECT_DOUBLE_EQ(image.K(1, 2), 120.0);
  expect_markers_project_through_K(image, markers);
}

TEST(CameraRenderer, LookAtCameraProjectsMarkersThroughKAtAnotherSize) {
  const auto markers = table_markers();
  auto world = marker_world(markers);
  CameraRenderer renderer(*world);
  const LookAtCamera camera{
      .position = {0.1, -0.3, 1.1}, .target = {0.5, 0.0, 0.6}, .fovy_degrees = 40};
  const CameraImage image =
      renderer.render(camera, {.width = 640, .height = 480, .segmentation = true});
  EXPECT_NEAR(image.K(1, 1), 240.0 / std::tan(20.0 * M_PI / 180.0), 1e-2);
  EXPECT_NEAR((image.world_from_camera.translation() - camera.position).norm(), 0.0, 1e-6);
  expect_markers_project_through_K(image, markers);
}

TEST(CameraRenderer, DepthIsMetresToTheTable) {
  auto world = marker_world({});
  CameraRenderer renderer(*world);
  // Straight down from 0.5 m above the table top, over the table centre.
  const LookAtCamera camera{.position = {0.45, 0.0, kTableTop + 0.5}, .target = {0.45, 0.0, 0.0}};
  const CameraImage image = renderer.render(camera, {.width = 160, .height = 120, .depth = true});
  ASSERT_EQ(image.depth.type(), CV_32F);
  // Camera z is the distance to the plane for every pixel that sees the table top.
  for (cv::Point p :
       {cv::Point(80, 60), cv::Point(10, 10), cv::Point(150, 110), cv::Point(20, 100)}) {
    EXPECT_NEAR(image.depth.at<float>(p), 0.5, 0.003) << "pixel " << p;
  }
}

TEST(CameraRenderer, DepthOfASlantedViewMatchesTheRayToThePlane) {
  auto world = marker_world({});
  CameraRenderer renderer(*world);
  const auto image = renderer.render("test_eye", {.width = 320, .height = 240, .depth = true});
  const Eigen::Matrix3d K_inverse = image.K.inverse();
  const Eigen::Matrix3d R = image.world_from_camera.linear();
  const Eigen::Vector3d t = image.world_from_camera.translation();
  int checked = 0;
  for (int row = 120; row < 240; row += 20) {
    for (int col = 40; col < 320; col += 40) {
      // Where the ray through the pixel centre meets the table-top plane z = kTableTop.
      const Eigen::Vector3d ray = R * (K_inverse * Eigen::Vector3d(col + 0.5, row + 0.5, 1.0));
      const double s = (kTableTop - t.z()) / ray.z();
      const Eigen::Vector3d hit = t + s * ray;
      if (std::abs(hit.x() - 0.45) > 0.25 || std::abs(hit.y()) > 0.45) continue;  // off the table
      EXPECT_NEAR(image.depth.at<float>(row, col), s, 0.004) << "pixel " << col << "," << row;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(CameraRenderer, SegmentationHasTableRoomAndBackground) {
  auto world = marker_world(table_markers());
  CameraRenderer renderer(*world);
  // From the table looking out over the wall: table, walls/floor (room) and the sky (background).
  const LookAtCamera camera{
      .position = {0.1, 0.0, 1.0}, .target = {3.0, 0.0, 1.2}, .fovy_degrees = 90};
  const CameraImage image =
      renderer.render(camera, {.width = 160, .height = 120, .segmentation = true});
  std::map<int, int> area;
  for (int r = 0; r < image.segmentation.rows; ++r) {
    for (int c = 0; c < image.segmentation.cols; ++c) ++area[image.segmentation.at<int>(r, c)];
  }
  const SceneIds ids = scene_ids();
  EXPECT_GT(area[ids.background], 100);
  EXPECT_GT(area[ids.room], 100);
  EXPECT_GT(area[ids.table], 100);
  for (const auto& [id, pixels] : area) {
    EXPECT_TRUE(id == ids.background || id == ids.room || id == ids.table || id >= kFirstMarkerId)
        << "unexpected id " << id;
  }
}

TEST(CameraRenderer, FramesAreNonTrivialAndRepeatable) {
  auto world = marker_world(table_markers());
  CameraRenderer renderer(*world);
  const auto first = renderer.render("test_eye", {.width = 320, .height = 240});
  ASSERT_EQ(first.rgb.type(), CV_8UC3);
  cv::Mat grey;
  cv::cvtColor(first.rgb, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, deviation;
  cv::meanStdDev(grey, mean, deviation);
  EXPECT_GT(deviation[0], 10.0);
  std::set<int> colours;
  for (int r = 0; r < first.rgb.rows; r += 2) {
    for (int c = 0; c < first.rgb.cols; c += 2) {
      const cv::Vec3b p = first.rgb.at<cv::Vec3b>(r, c);
      colours.insert((p[0] >> 4) << 8 | (p[1] >> 4) << 4 | (p[2] >> 4));
    }
  }
  EXPECT_GT(colours.size(), 20u);
  // Same world, same frame: the same bytes; and a second world from the same spec too.
  const auto again = renderer.render("test_eye", {.width = 320, .height = 240});
  EXPECT_EQ(cv::norm(first.rgb, again.rgb, cv::NORM_INF), 0.0);
  auto twin = marker_world(table_markers());
  CameraRenderer twin_renderer(*twin);
  const auto other = twin_renderer.render("test_eye", {.width = 320, .height = 240});
  EXPECT_EQ(cv::norm(first.rgb, other.rgb, cv::NORM_INF), 0.0);
}

TEST(CameraRenderer, QualityModeDrawsShadows) {
  auto fast_world = marker_world(table_markers(), RenderQuality::speed);
  auto nice_world = marker_world(table_markers(), RenderQuality::quality);
  CameraRenderer fast(*fast_world, {.quality = RenderQuality::speed});
  CameraRenderer nice(*nice_world, {.quality = RenderQuality::quality});
  const auto a = fast.render("test_eye", {.width = 320, .height = 240});
  const auto b = nice.render("test_eye", {.width = 320, .height = 240});
  cv::Mat difference;
  cv::absdiff(a.rgb, b.rgb, difference);
  EXPECT_GT(cv::mean(difference)[0], 0.5);   // shadows and reflections change the picture
  EXPECT_LT(cv::mean(difference)[0], 60.0);  // but it is the same scene
}

TEST(CameraRenderer, RejectsUnknownCamerasAndOversizedImages) {
  auto world = marker_world({});
  CameraRenderer renderer(*world);
  EXPECT_THROW(renderer.render("no_such_eye", {}), Error);
  try {
    renderer.render("test_eye", {.width = renderer.max_width() + 1, .height = 240});
    FAIL() << "an image larger than the off-screen buffer must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("off-screen buffer"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace icub::sim
