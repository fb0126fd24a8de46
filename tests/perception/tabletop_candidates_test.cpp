// The depth-based candidate finder on synthetic depth images (ray-cast boxes on a table, a floor
// and a wall, no rendering): the table plane is recovered, every box is found once with its
// centre, a box partly hiding another stays separate, an empty table gives no candidate, and bad
// inputs are errors naming the field.
#include "perception/tabletop_candidates.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "common/error.hpp"

namespace icub::perception {
namespace {

constexpr double kTable = 0.55;

struct SyntheticView {
  cv::Mat depth;
  Eigen::Matrix3d K;
  Eigen::Isometry3d world_from_camera;
};

// Slab intersection of a ray with an axis-aligned box; +inf when missed.
double hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::AlignedBox3d& b) {
  double t0 = 0, t1 = INFINITY;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < b.min()[i] || o[i] > b.max()[i]) return INFINITY;
      continue;
    }
    double a = (b.min()[i] - o[i]) / d[i], c = (b.max()[i] - o[i]) / d[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a), t1 = std::min(t1, c);
  }
  return t0 <= t1 ? t0 : INFINITY;
}

// The robot's eye at (0.1, 0, 0.9) looking at the table middle; a table top at 0.55 m over
// x 0.15..0.75, y ±0.5; the floor; a wall at x = 2.5; and the given boxes standing on the table.
SyntheticView render(const std::vector<Eigen::AlignedBox3d>& boxes) {
  SyntheticView v;
  const int w = 320, h = 240;
  v.K << 219, 0, 160, 0, 219, 120, 0, 0, 1;
  const Eigen::Vector3d eye(0.1, 0.0, 0.9), target(0.46, 0.0, 0.58);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  v.world_from_camera.linear() << x, y, z;
  v.world_from_camera.translation() = eye;
  v.depth = cv::Mat(h, w, CV_32F);
  std::vector<Eigen::AlignedBox3d> solids = boxes;
  solids.emplace_back(Eigen::Vector3d(0.15, -0.5, kTable - 0.03),
                      Eigen::Vector3d(0.75, 0.5, kTable));
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      // Unnormalised camera ray (x', y', 1): the ray parameter is the optical-axis depth.
      const Eigen::Vector3d ray_cam((c + 0.5 - 160) / 219.0, (r + 0.5 - 120) / 219.0, 1.0);
      const Eigen::Vector3d d = v.world_from_camera.linear() * ray_cam;
      double t = INFINITY;
      for (const auto& b : solids) t = std::min(t, hit_box(eye, d, b));
      if (d.z() < 0) t = std::min(t, -eye.z() / d.z());         // floor
      if (d.x() > 0) t = std::min(t, (2.5 - eye.x()) / d.x());  // wall
      v.depth.at<float>(r, c) = std::isfinite(t) ? static_cast<float>(t) : 0.0f;
    }
  return v;
}

Eigen::AlignedBox3d box_on_table(double x, double y, double sx, double sy, double sz) {
  return {Eigen::Vector3d(x - sx / 2, y - sy / 2, kTable),
          Eigen::Vector3d(x + sx / 2, y + sy / 2, kTable + sz)};
}

TEST(TablePlane, IsRecoveredFromDepth) {
  const SyntheticView v = render({box_on_table(0.4, 0.1, 0.06, 0.06, 0.1)});
  const TablePlane plane = fit_table_plane(v.depth, v.K, v.world_from_camera, {});
  EXPECT_NEAR(plane.offset / plane.normal.z(), kTable, 0.003);
  EXPECT_GT(plane.normal.z(), std::cos(1.0 * 3.14159265358979 / 180));
  EXPECT_GT(plane.inliers, plane.sampled / 3);
  // The table's extent: its far edge and sides as far as the view reaches.
  EXPECT_NEAR(plane.extent.max().x(), 0.75, 0.03);
}

TEST(CandidateBlobs, FindsEveryBoxOnceWithItsCentre) {
  const std::vector<Eigen::AlignedBox3d> boxes = {
      box_on_table(0.38, 0.15, 0.06, 0.06, 0.10), box_on_table(0.50, -0.12, 0.05, 0.05, 0.18),
      box_on_table(0.45, 0.0, 0.08, 0.08, 0.06), box_on_table(0.60, 0.2, 0.08, 0.12, 0.08)};
  const SyntheticView v = render(boxes);
  const TablePlane plane = fit_table_plane(v.depth, v.K, v.world_from_camera, {});
  const CandidateBlobs found = find_candidate_blobs(v.depth, v.K, v.world_from_camera, plane, {});
  ASSERT_EQ(found.blobs.size(), boxes.size());
  for (const auto& box : boxes) {
    int matches = 0;
    for (const auto& blob : found.blobs) {
      const Eigen::Vector2d d = (blob.bounds.center() - box.center()).head<2>();
      if (d.norm() < 0.04) ++matches;
      EXPECT_LE(blob.bounds.max().z(), kTable + 0.19);
    }
    EXPECT_EQ(matches, 1) << "box at " << box.center().transpose();
  }
  // Left to right in the image, labels consistent with the blobs' pixel counts.
  for (size_t k = 1; k < found.blobs.size(); ++k)
    EXPECT_LE(found.blobs[k - 1].box.centre().x, found.blobs[k].box.centre().x);
  for (size_t k = 0; k < found.blobs.size(); ++k)
    EXPECT_EQ(cv::countNonZero(found.labels == static_cast<int>(k) + 1), found.blobs[k].pixels);
}

TEST(CandidateBlobs, KeepsAnOccludedBoxSeparate) {
  // A tall box behind a short one: in the image they touch, in depth they do not.
  const std::vector<Eigen::AlignedBox3d> boxes = {box_on_table(0.40, 0.0, 0.06, 0.08, 0.07),
                                                  box_on_table(0.52, 0.0, 0.06, 0.08, 0.16)};
  const SyntheticView v = render(boxes);
  const TablePlane plane = fit_table_plane(v.depth, v.K, v.world_from_camera, {});
  const CandidateBlobs found = find_candidate_blobs(v.depth, v.K, v.world_from_camera, plane, {});
  ASSERT_EQ(found.blobs.size(), 2u);
  const double dx = std::abs(found.blobs[0].centroid.x() - found.blobs[1].centroid.x());
  EXPECT_GT(dx, 0.08);
}

TEST(CandidateBlobs, EmptyTableGivesNoCandidate) {
  const SyntheticView v = render({});
  const TablePlane plane = fit_table_plane(v.depth, v.K, v.world_from_camera, {});
  const CandidateBlobs found = find_candidate_blobs(v.depth, v.K, v.world_from_camera, plane, {});
  EXPECT_TRUE(found.blobs.empty());
  EXPECT_EQ(cv::countNonZero(found.labels), 0);
}

TEST(CandidateBlobs, BadInputsAreErrorsNamingTheField) {
  const SyntheticView v = render({});
  CandidateFinderOptions bad;
  bad.min_pixels = 0;
  try {
    fit_table_plane(v.depth, v.K, v.world_from_camera, bad);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("min_pixels"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fit_table_plane(cv::Mat(), v.K, v.world_from_camera, {}), Error);
  // A view with no horizontal surface (a wall straight ahead) has no table.
  cv::Mat wall(240, 320, CV_32F, cv::Scalar(1.0f));
  Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
  level.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera z along world +x
  EXPECT_THROW(fit_table_plane(wall, v.K, level, {}), Error);
}

}  // namespace
}  // namespace icub::perception
