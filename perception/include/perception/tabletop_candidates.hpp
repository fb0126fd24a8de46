// Table-top object candidates from one eye's DEPTH image — no ground truth involved.
//
// Every valid depth pixel is back-projected into the world (the camera's K and pose, the
// renderer's conventions of sim/runtime/camera_renderer.hpp). RANSAC finds the dominant
// near-horizontal plane (the table top), refined by least squares on its inliers; the table's
// extent is the robust (percentile) box of the inliers' floor-plane coordinates. Points 1–40 cm
// above the plane and over the table are "object" pixels; they are joined into blobs by
// 4-connectivity, but only across neighbours whose depths agree (so an object partly hiding another
// one stays a separate blob); blobs whose floor-plane footprints overlap are merged (one object
// seen in two pieces, e.g. a mug and its handle) and small blobs are dropped. Each blob gives a
// pixel box, a 3-D centroid and the world box of its points.
//
//   TablePlane table = fit_table_plane(eye.depth, eye.K, eye.world_from_camera, {});
//   CandidateBlobs found = find_candidate_blobs(eye.depth, eye.K, eye.world_from_camera, table,
//   {}); for (const CandidateBlob& b : found.blobs) ... b.box, b.centroid, b.bounds ...
//   found.labels  // CV_32S, blob index + 1 per pixel, 0 elsewhere (for scoring and pictures)
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "perception/image_box.hpp"

namespace icub::perception {

struct CandidateFinderOptions {
  double max_range = 2.0;              // depth pixels farther than this are ignored (m)
  int plane_stride = 3;                // pixel stride of the points used by RANSAC
  int ransac_iterations = 300;         // plane hypotheses
  double plane_tolerance = 0.006;      // inlier distance to the plane (m)
  double max_tilt_degrees = 15.0;      // plane normal within this angle of world +z
  double min_height = 0.012;           // object points: at least this far above the plane (m)
  double max_height = 0.40;            // ... and at most this far (m)
  double table_margin = 0.02;          // object points' floor position within the table box + this
  double depth_jump = 0.02;            // neighbours join a blob if depths differ less than this
  double depth_jump_per_metre = 0.03;  //   plus this times the depth (m per m)
  int min_pixels = 40;                 // smaller blobs are dropped (px, at 320×240)
  double footprint_overlap = 0.5;      // merge blobs whose footprints overlap this share of the
                                       // smaller one's
  std::uint64_t seed = 1;              // RANSAC sampling
  void check() const;                  // throws icub::Error (bad_usage) naming the bad field
};

// The table plane n·x = offset (n unit, pointing up) and the table's extent in the floor plane.
struct TablePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;           // for a horizontal plane: the table height (m)
  Eigen::AlignedBox2d extent;  // floor-plane (x, y) box of the inliers (percentiles)
  int inliers = 0;             // of the sampled points
  int sampled = 0;             // points RANSAC looked at
  double height_above(const Eigen::Vector3d& point) const { return normal.dot(point) - offset; }
};

struct CandidateBlob {
  perception::ImageBox box;                            // pixel box in the image
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // mean of the blob's world points (m)
  Eigen::AlignedBox3d bounds;                          // world box of the blob's points (m)
  int pixels = 0;
};

struct CandidateBlobs {
  std::vector<CandidateBlob> blobs;  // left to right (box centre x)
  cv::Mat labels;                    // CV_32S: index in `blobs` + 1, 0 for no blob
};

// Back-projects pixel (column c, row r) with depth z (optical-axis metres) to the world; the
// pixel's centre is (c + 0.5, r + 0.5) in K's convention.
Eigen::Vector3d back_project_pixel(int c, int r, double z, const Eigen::Matrix3d& K,
                                   const Eigen::Isometry3d& world_from_camera);

// Throws icub::Error if no near-horizontal plane with enough support is found.
TablePlane fit_table_plane(const cv::Mat& depth, const Eigen::Matrix3d& K,
                           const Eigen::Isometry3d& world_from_camera,
                           const CandidateFinderOptions& options);

CandidateBlobs find_candidate_blobs(const cv::Mat& depth, const Eigen::Matrix3d& K,
                                    const Eigen::Isometry3d& world_from_camera,
                                    const TablePlane& table, const CandidateFinderOptions& options);

}  // namespace icub::perception
