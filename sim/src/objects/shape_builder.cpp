#include "shape_builder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace icub::sim {

double ShapeBuilder::param(const std::string& key) const {
  const auto it = spec.shape_params.find(key);
  return it != spec.shape_params.end() ? it->second : shape_defaults(spec.shape).at(key);
}

int ShapeBuilder::count(const std::string& key, int lo, int hi) const {
  return std::clamp(static_cast<int>(std::lround(param(key))), lo, hi);
}

Mesh moved(Mesh m, const V3& offset) {
  m.translate(offset);
  return m;
}

Mesh turned(Mesh m, const V3& axis, double angle) {
  m.rotate(Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix());
  return m;
}

Mesh cylinder(double radius, double height, int segments) {
  return revolve({{0, 0}, {radius, 0}, {radius, height}, {0, height}}, segments);
}

Mesh cylinder_at(double radius, double length, const V3& axis, const V3& centre, int segments) {
  Mesh m = cylinder(radius, length, segments);
  m.translate({0, 0, -length / 2});
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(V3::UnitZ(), axis);
  m.rotate(q.toRotationMatrix());
  return moved(m, centre);
}

Mesh ellipsoid_at(const V3& radii, const V3& centre, int segments) {
  return moved(ellipsoid(radii, std::max(8, segments / 2), segments), centre);
}

Mesh box_at(const V3& size, const V3& centre) {
  return moved(box(size), centre);
}

Mesh flat_bottomed_ellipsoid(const V3& radii, double cut, const V3& centre, int segments) {
  const double theta0 = std::acos(cut);
  std::vector<ProfilePoint> profile{{0, -radii.z() * cut}};
  const int rings = std::max(8, segments / 2);
  for (int i = 0; i < rings; ++i) {
    const double theta = theta0 + (kShapePi - theta0) * i / rings;
    profile.push_back({radii.x() * std::sin(theta), -radii.z() * std::cos(theta)});
  }
  profile.push_back({0, radii.z()});
  Mesh m = revolve(profile, segments);
  m.scale({1, radii.y() / radii.x(), 1});
  return moved(m, centre);
}

std::vector<V2> rounded_rect(double width, double height, double corner, int corner_points) {
  const double r = std::clamp(corner, 1e-5, std::min(width, height) / 2 * 0.999);
  const V2 centres[4] = {{width / 2 - r, -height / 2 + r},
                         {width / 2 - r, height / 2 - r},
                         {-width / 2 + r, height / 2 - r},
                         {-width / 2 + r, -height / 2 + r}};
  std::vector<V2> out;
  const int n = std::max(2, corner_points);
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < n; ++k) {
      const double a = kShapePi / 2 * (c - 1 + static_cast<double>(k) / (n - 1));
      out.push_back(centres[c] + r * V2(std::cos(a), std::sin(a)));
    }
  }
  return out;
}

std::vector<V2> superellipse(double a, double b, double power, int points) {
  std::vector<V2> out;
  for (int k = 0; k < points; ++k) {
    const double t = 2 * kShapePi * k / points;
    const double c = std::cos(t), s = std::sin(t);
    out.emplace_back(a * std::copysign(std::pow(std::abs(c), 2 / power), c),
                     b * std::copysign(std::pow(std::abs(s), 2 / power), s));
  }
  return out;
}

Mesh slab_xy(const std::vector<V2>& outline, double thickness, double z0) {
  // extrude() takes (x, z) outlines along y; a quarter turn about x maps (x, z) to (x, −y), so
  // the outline is mirrored in its second coordinate and reversed to stay counter-clockwise.
  std::vector<V2> mirrored(outline.rbegin(), outline.rend());
  for (V2& p : mirrored) p.y() = -p.y();
  Mesh m = turned(extrude(mirrored, thickness), V3::UnitX(), kShapePi / 2);
  return moved(m, {0, 0, z0 + thickness / 2});
}

Mesh slab_yz(const std::vector<V2>& outline, double thickness, double x0) {
  // A quarter turn about z maps the outline's x onto y and the extrusion axis y onto −x.
  Mesh m = turned(extrude(outline, thickness), V3::UnitZ(), kShapePi / 2);
  return moved(m, {x0, 0, 0});
}

Mesh revolved(const std::vector<ProfilePoint>& profile, int segments, double sx, double sy) {
  Mesh m = revolve(profile, segments);
  m.scale({sx, sy, 1});
  return m;
}

Mesh merged(const std::vector<Mesh>& meshes) {
  Mesh out;
  for (const Mesh& m : meshes) out.append(m);
  return out;
}

}  // namespace icub::sim
