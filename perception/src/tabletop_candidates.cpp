#include "perception/tabletop_candidates.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "common/error.hpp"

namespace icub::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool valid_depth(float z, double max_range) {
  return std::isfinite(z) && z > 0.0f && z < max_range;
}

void check_inputs(const cv::Mat& depth) {
  if (depth.empty() || depth.type() != CV_32F) {
    throw usage_error("expected a non-empty CV_32F depth image (metres)", "depth");
  }
}

// Least-squares plane through points (centroid + smallest principal axis), normal pointing up.
void refine_plane(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d* normal,
                  double* offset) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Vector3d n = solver.eigenvectors().col(0);  // smallest eigenvalue first
  if (n.z() < 0) n = -n;
  *normal = n;
  *offset = n.dot(mean);
}

double percentile(std::vector<double> values, double fraction) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(fraction * values.size()));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// Union-find over pixel indices.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

struct BlobAccumulator {
  int min_c = 1 << 30, min_r = 1 << 30, max_c = -1, max_r = -1;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::AlignedBox3d bounds;
  int pixels = 0;
  std::vector<int> members;  // root ids of the pixel sets merged into this blob
  void add(int c, int r, const Eigen::Vector3d& p) {
    min_c = std::min(min_c, c), max_c = std::max(max_c, c);
    min_r = std::min(min_r, r), max_r = std::max(max_r, r);
    sum += p;
    bounds.extend(p);
    ++pixels;
  }
  void absorb(const BlobAccumulator& o) {
    min_c = std::min(min_c, o.min_c), max_c = std::max(max_c, o.max_c);
    min_r = std::min(min_r, o.min_r), max_r = std::max(max_r, o.max_r);
    sum += o.sum;
    bounds.extend(o.bounds);
    pixels += o.pixels;
    members.insert(members.end(), o.members.begin(), o.members.end());
  }
  double footprint_area() const {
    const Eigen::Vector3d s = bounds.sizes();
    return std::max(s.x(), 1e-3) * std::max(s.y(), 1e-3);
  }
};

double footprint_intersection(const BlobAccumulator& a, const BlobAccumulator& b) {
  const double ix = std::min(a.bounds.max().x(), b.bounds.max().x()) -
                    std::max(a.bounds.min().x(), b.bounds.min().x());
  const double iy = std::min(a.bounds.max().y(), b.bounds.max().y()) -
                    std::max(a.bounds.min().y(), b.bounds.min().y());
  return ix > 0 && iy > 0 ? ix * iy : 0.0;
}

}  // namespace

void CandidateFinderOptions::check() const {
  if (!(max_range > 0)) throw usage_error("must be positive", "CandidateFinderOptions.max_range");
  if (plane_stride < 1) throw usage_error("must be >= 1", "CandidateFinderOptions.plane_stride");
  if (ransac_iterations < 1)
    throw usage_error("must be >= 1", "CandidateFinderOptions.ransac_iterations");
  if (!(plane_tolerance > 0))
    throw usage_error("must be positive", "CandidateFinderOptions.plane_tolerance");
  if (!(max_tilt_degrees > 0 && max_tilt_degrees < 90))
    throw usage_error("must be in (0, 90) degrees", "CandidateFinderOptions.max_tilt_degrees");
  if (!(min_height > 0 && max_height > min_height))
    throw usage_error("need 0 < min_height < max_height", "CandidateFinderOptions.min_height");
  if (table_margin < 0) throw usage_error("must be >= 0", "CandidateFinderOptions.table_margin");
  if (!(depth_jump > 0) || depth_jump_per_metre < 0)
    throw usage_error("must be positive", "CandidateFinderOptions.depth_jump");
  if (min_pixels < 1) throw usage_error("must be >= 1", "CandidateFinderOptions.min_pixels");
  if (!(footprint_overlap > 0 && footprint_overlap <= 1))
    throw usage_error("must be in (0, 1]", "CandidateFinderOptions.footprint_overlap");
}

Eigen::Vector3d back_project_pixel(int c, int r, double z, const Eigen::Matrix3d& K,
                                   const Eigen::Isometry3d& world_from_camera) {
  const Eigen::Vector3d camera((c + 0.5 - K(0, 2)) / K(0, 0) * z, (r + 0.5 - K(1, 2)) / K(1, 1) * z,
                               z);
  return world_from_camera * camera;
}

TablePlane fit_table_plane(const cv::Mat& depth, const Eigen::Matrix3d& K,
                           const Eigen::Isometry3d& world_from_camera,
                           const CandidateFinderOptions& options) {
  options.check();
  check_inputs(depth);
  std::vector<Eigen::Vector3d> points;
  for (int r = 0; r < depth.rows; r += options.plane_stride)
    for (int c = 0; c < depth.cols; c += options.plane_stride) {
      const float z = depth.at<float>(r, c);
      if (valid_depth(z, options.max_range))
        points.push_back(back_project_pixel(c, r, z, K, world_from_camera));
    }
  if (points.size() < 30) {
    throw Error("too few valid depth pixels to find the table plane").field("depth");
  }
  std::mt19937_64 random(options.seed);
  std::uniform_int_distribution<size_t> pick(0, points.size() - 1);
  const double min_up = std::cos(options.max_tilt_degrees * kPi / 180.0);
  int best_count = 0;
  Eigen::Vector3d best_normal = Eigen::Vector3d::UnitZ();
  double best_offset = 0;
  for (int it = 0; it < options.ransac_iterations; ++it) {
    const Eigen::Vector3d& a = points[pick(random)];
    const Eigen::Vector3d& b = points[pick(random)];
    const Eigen::Vector3d& c = points[pick(random)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    if (n.z() < 0) n = -n;
    if (n.z() < min_up) continue;  // not a table-like plane (a wall, an object's side)
    const double offset = n.dot(a);
    int count = 0;
    for (const auto& p : points) count += std::abs(n.dot(p) - offset) < options.plane_tolerance;
    if (count > best_count) best_count = count, best_normal = n, best_offset = offset;
  }
  if (best_count < 30) {
    throw Error("no near-horizontal plane (table) found in the depth image").field("depth");
  }
  TablePlane plane;
  std::vector<Eigen::Vector3d> inliers;
  for (const auto& p : points)
    if (std::abs(best_normal.dot(p) - best_offset) < options.plane_tolerance) inliers.push_back(p);
  refine_plane(inliers, &plane.normal, &plane.offset);
  if (plane.normal.z() < min_up) plane.normal = best_normal, plane.offset = best_offset;
  std::vector<double> xs, ys;
  for (const auto& p : inliers) xs.push_back(p.x()), ys.push_back(p.y());
  plane.extent = Eigen::AlignedBox2d(Eigen::Vector2d(percentile(xs, 0.01), percentile(ys, 0.01)),
                                     Eigen::Vector2d(percentile(xs, 0.99), percentile(ys, 0.99)));
  plane.inliers = static_cast<int>(inliers.size());
  plane.sampled = static_cast<int>(points.size());
  return plane;
}

CandidateBlobs find_candidate_blobs(const cv::Mat& depth, const Eigen::Matrix3d& K,
                                    const Eigen::Isometry3d& world_from_camera,
                                    const TablePlane& table,
                                    const CandidateFinderOptions& options) {
  options.check();
  check_inputs(depth);
  const int rows = depth.rows, cols = depth.cols;
  std::vector<Eigen::Vector3d> world(static_cast<size_t>(rows) * cols);
  std::vector<unsigned char> object(world.size(), 0);
  Eigen::AlignedBox2d over_table = table.extent;
  over_table.min().array() -= options.table_margin;
  over_table.max().array() += options.table_margin;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const float z = depth.at<float>(r, c);
      if (!valid_depth(z, options.max_range)) continue;
      const int i = r * cols + c;
      world[i] = back_project_pixel(c, r, z, K, world_from_camera);
      const double h = table.height_above(world[i]);
      object[i] = h > options.min_height && h < options.max_height &&
                  over_table.contains(Eigen::Vector2d(world[i].x(), world[i].y()));
    }

  // Connected components, cut at depth discontinuities.
  DisjointSets sets(rows * cols);
  auto joinable = [&](int i, int j) {
    if (!object[i] || !object[j]) return false;
    const int ri = i / cols, ci = i % cols, rj = j / cols, cj = j % cols;
    const double zi = depth.at<float>(ri, ci), zj = depth.at<float>(rj, cj);
    return std::abs(zi - zj) < options.depth_jump + options.depth_jump_per_metre * std::min(zi, zj);
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int i = r * cols + c;
      if (!object[i]) continue;
      if (c + 1 < cols && joinable(i, i + 1)) sets.join(i, i + 1);
      if (r + 1 < rows && joinable(i, i + cols)) sets.join(i, i + cols);
    }
  std::vector<int> slot(rows * cols, -1);
  std::vector<BlobAccumulator> parts;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int i = r * cols + c;
      if (!object[i]) continue;
      const int root = sets.find(i);
      if (slot[root] < 0) {
        slot[root] = static_cast<int>(parts.size());
        parts.emplace_back();
        parts.back().members.push_back(root);
      }
      parts[slot[root]].add(c, r, world[i]);
    }
  // Drop specks first (edge pixels, noise), then merge pieces of one object (overlapping
  // footprints on the table), largest first so that small pieces join their object.
  std::vector<BlobAccumulator> kept;
  const int speck = std::max(3, options.min_pixels / 8);
  for (auto& p : parts)
    if (p.pixels >= speck) kept.push_back(std::move(p));
  std::sort(kept.begin(), kept.end(),
            [](const auto& a, const auto& b) { return a.pixels > b.pixels; });
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t a = 0; a < kept.size() && !merged; ++a)
      for (size_t b = a + 1; b < kept.size() && !merged; ++b) {
        const double smaller = std::min(kept[a].footprint_area(), kept[b].footprint_area());
        if (footprint_intersection(kept[a], kept[b]) >= options.footprint_overlap * smaller) {
          kept[a].absorb(kept[b]);
          kept.erase(kept.begin() + static_cast<long>(b));
          merged = true;
        }
      }
  }
  std::erase_if(kept, [&](const auto& p) { return p.pixels < options.min_pixels; });
  std::sort(kept.begin(), kept.end(),
            [](const auto& a, const auto& b) { return a.min_c + a.max_c < b.min_c + b.max_c; });

  CandidateBlobs result;
  result.labels = cv::Mat(rows, cols, CV_32S, cv::Scalar(0));
  std::vector<int> label_of_root(rows * cols, 0);
  for (size_t k = 0; k < kept.size(); ++k) {
    const BlobAccumulator& p = kept[k];
    for (int root : p.members) label_of_root[root] = static_cast<int>(k) + 1;
    CandidateBlob blob;
    blob.box = {static_cast<double>(p.min_c), static_cast<double>(p.min_r),
                static_cast<double>(p.max_c - p.min_c + 1),
                static_cast<double>(p.max_r - p.min_r + 1)};
    blob.centroid = p.sum / p.pixels;
    blob.bounds = p.bounds;
    blob.pixels = p.pixels;
    result.blobs.push_back(blob);
  }
  for (int i = 0; i < rows * cols; ++i)
    if (object[i]) result.labels.at<int>(i / cols, i % cols) = label_of_root[sets.find(i)];
  return result;
}

}  // namespace icub::perception
