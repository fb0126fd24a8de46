#include "sim/objects/procedural_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <tuple>

#include "common/error.hpp"

namespace icub::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// Rings of `columns` vertices each (the last column duplicates the first for the uv seam), joined
// by quads; ring r and r+1 give triangles wound so that the normal points along
// (ring direction) × (column direction).
void add_grid(Mesh& mesh, int base, int rows, int columns) {
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < columns; ++c) {
      const int a = base + r * columns + c;
      const int b = a + 1;
      const int d = a + columns;
      const int e = d + 1;
      mesh.triangles.push_back({a, b, e});
      mesh.triangles.push_back({a, e, d});
    }
  }
}

// Drops triangles with two equal corners (the fans at a pole of a grid whose ring has radius 0
// keep one non-degenerate triangle per quad).
void drop_degenerate(Mesh& mesh) {
  std::vector<std::array<int, 3>> kept;
  kept.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = (mesh.positions[t[1]] - mesh.positions[t[0]])
                                  .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    if (n.norm() > 1e-14) kept.push_back(t);
  }
  mesh.triangles = std::move(kept);
}

double interpolate(const std::vector<double>& values, double t) {
  const double x = std::clamp(t, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), values.size() - 2);
  const double f = x - static_cast<double>(i);
  return values[i] * (1 - f) + values[i + 1] * f;
}

// Vertex normals: area-weighted face normals summed over vertices at the same position whose
// faces bend by less than ~50 degrees (smooth across uv seams, sharp at box edges).
std::vector<Eigen::Vector3d> vertex_normals(const Mesh& mesh) {
  std::vector<Eigen::Vector3d> own(mesh.positions.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = (mesh.positions[t[1]] - mesh.positions[t[0]])
                                  .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (int k : t) own[k] += n;
  }
  std::map<std::tuple<long, long, long>, std::vector<int>> groups;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d& p = mesh.positions[i];
    groups[{std::lround(p.x() * 1e7), std::lround(p.y() * 1e7), std::lround(p.z() * 1e7)}]
        .push_back(static_cast<int>(i));
  }
  std::vector<Eigen::Vector3d> normals(mesh.positions.size());
  for (const auto& [key, members] : groups) {
    for (int i : members) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      const Eigen::Vector3d mine = own[i].normalized();
      for (int j : members) {
        if (own[j].norm() > 0 && own[j].normalized().dot(mine) > 0.64) sum += own[j];
      }
      normals[i] = sum.norm() > 0 ? sum.normalized() : Eigen::Vector3d::UnitZ();
    }
  }
  return normals;
}

}  // namespace

void Mesh::append(const Mesh& other) {
  const int base = static_cast<int>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

void Mesh::translate(const Eigen::Vector3d& offset) {
  for (auto& p : positions) p += offset;
}

void Mesh::rotate(const Eigen::Matrix3d& rotation) {
  for (auto& p : positions) p = rotation * p;
}

void Mesh::scale(const Eigen::Vector3d& factors) {
  for (auto& p : positions) p = p.cwiseProduct(factors);
  if (factors.prod() < 0) {
    for (auto& t : triangles) std::swap(t[1], t[2]);
  }
}

Mesh revolve(const std::vector<ProfilePoint>& profile, int segments) {
  if (profile.size() < 3)
    throw Error("a revolution profile needs at least 3 points").field("profile");
  if (segments < 3) throw Error("at least 3 segments are needed").field("segments");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const bool end = i == 0 || i + 1 == profile.size();
    if (end && profile[i].radius != 0)
      throw Error("a revolution profile must start and end on the axis").field("profile");
    if (!end && !(profile[i].radius > 0))
      throw Error("inner profile points need a positive radius").field("profile");
  }
  std::vector<double> arc(profile.size(), 0.0);
  for (std::size_t i = 1; i < profile.size(); ++i) {
    arc[i] = arc[i - 1] +
             std::hypot(profile[i].radius - profile[i - 1].radius, profile[i].z - profile[i - 1].z);
  }
  Mesh mesh;
  const int columns = segments + 1;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    for (int c = 0; c < columns; ++c) {
      const double u = static_cast<double>(c) / segments;
      const double angle = 2 * kPi * u;
      mesh.positions.emplace_back(profile[i].radius * std::cos(angle),
                                  profile[i].radius * std::sin(angle), profile[i].z);
      mesh.uvs.emplace_back(u, arc[i] / arc.back());
    }
  }
  // Around (column) × up the profile (row) points outward along an outer wall that rises.
  add_grid(mesh, 0, static_cast<int>(profile.size()), columns);
  drop_degenerate(mesh);
  return mesh;
}

double revolved_volume(const std::vector<ProfilePoint>& profile) {
  // Signed frusta between consecutive points: going up (dz > 0) along the outer wall adds volume,
  // going down the inner wall removes the cavity.
  double v = 0;
  for (std::size_t i = 1; i < profile.size(); ++i) {
    const double r1 = profile[i - 1].radius;
    const double r2 = profile[i].radius;
    const double dz = profile[i].z - profile[i - 1].z;
    v += kPi / 3.0 * dz * (r1 * r1 + r1 * r2 + r2 * r2);
  }
  return v;
}

Mesh ellipsoid(const Eigen::Vector3d& radii, int rings, int segments) {
  if (rings < 2) throw Error("an ellipsoid needs at least 2 rings").field("rings");
  if ((radii.array() <= 0).any()) throw Error("ellipsoid radii must be positive").field("radii");
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= rings; ++i) {
    const double theta = kPi * i / rings;
    profile.push_back(
        {i == 0 || i == rings ? 0.0 : radii.x() * std::sin(theta), -radii.z() * std::cos(theta)});
  }
  Mesh mesh = revolve(profile, segments);
  mesh.scale({1, radii.y() / radii.x(), 1});
  return mesh;
}

Mesh box(const Eigen::Vector3d& size) {
  if ((size.array() <= 0).any()) throw Error("box size must be positive").field("size");
  Mesh mesh;
  const Eigen::Vector3d h = size / 2;
  // Each face: an outward normal axis and two in-face axes (u, v) with u × v = normal.
  const std::array<std::array<Eigen::Vector3d, 3>, 6> faces{{
      {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
      {-Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
      {Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()},
      {-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()},
      {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
      {-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY()},
  }};
  for (const auto& [n, u, v] : faces) {
    const int base = static_cast<int>(mesh.positions.size());
    for (int k = 0; k < 4; ++k) {
      const double su = (k == 1 || k == 2) ? 1 : -1;
      const double sv = (k >= 2) ? 1 : -1;
      mesh.positions.push_back((n + su * u + sv * v).cwiseProduct(h));
      mesh.uvs.emplace_back((su + 1) / 2, (sv + 1) / 2);
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangles.push_back({base, base + 2, base + 3});
  }
  return mesh;
}

Mesh extrude(const std::vector<Eigen::Vector2d>& polygon, double width) {
  if (polygon.size() < 3) throw Error("a polygon needs at least 3 points").field("polygon");
  if (!(width > 0)) throw Error("extrusion width must be positive").field("width");
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : polygon) centroid += p;
  centroid /= static_cast<double>(polygon.size());
  Eigen::Vector2d lo = polygon[0], hi = polygon[0];
  for (const auto& p : polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = polygon[i] - centroid;
    const Eigen::Vector2d b = polygon[(i + 1) % n] - centroid;
    if (a.x() * b.y() - a.y() * b.x() <= 0)
      throw Error("the polygon must be counter-clockwise and star-shaped about its centroid")
          .field("polygon");
  }
  auto uv_of = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d {
    return (p - lo).cwiseQuotient(hi - lo);
  };
  Mesh mesh;
  const double y[2] = {-width / 2, width / 2};
  // Caps: fans about the centroid; the −y cap faces −y (polygon counter-clockwise seen from −y).
  for (int side = 0; side < 2; ++side) {
    const int base = static_cast<int>(mesh.positions.size());
    mesh.positions.emplace_back(centroid.x(), y[side], centroid.y());
    mesh.uvs.push_back(uv_of(centroid));
    for (const auto& p : polygon) {
      mesh.positions.emplace_back(p.x(), y[side], p.y());
      mesh.uvs.push_back(uv_of(p));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const int a = base + 1 + static_cast<int>(i);
      const int b = base + 1 + static_cast<int>((i + 1) % n);
      if (side == 0)
        mesh.triangles.push_back({base, a, b});
      else
        mesh.triangles.push_back({base, b, a});
    }
  }
  // Sides: one quad per polygon edge, its own four vertices (sharp edges).
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    const int base = static_cast<int>(mesh.positions.size());
    for (const auto* p : {&a, &b}) {
      for (double yy : y) {
        mesh.positions.emplace_back(p->x(), yy, p->y());
        mesh.uvs.push_back(uv_of(*p));
      }
    }
    // base: a(-y), a(+y), b(-y), b(+y); outward = edge direction × (+y) in x-z.
    mesh.triangles.push_back({base, base + 1, base + 3});
    mesh.triangles.push_back({base, base + 3, base + 2});
  }
  return mesh;
}

Mesh bent_tube(double bend_radius, double arc_angle, const std::vector<double>& radii, int stations,
               int segments, bool flat_side) {
  if (radii.size() < 3 || radii.front() != 0 || radii.back() != 0)
    throw Error("tube radii need at least 3 values, first and last 0").field("radii");
  if (!(bend_radius > 0) || !(arc_angle > 1e-3) || arc_angle > 2 * kPi)
    throw Error("bend radius must be positive and the arc in (0, 2π]").field("arc_angle");
  if (stations < 3 || segments < 3) throw Error("too few stations or segments").field("stations");
  Mesh mesh;
  const int columns = segments + 1;
  for (int s = 0; s < stations; ++s) {
    const double t = static_cast<double>(s) / (stations - 1);
    const double phi = (t - 0.5) * arc_angle;
    const Eigen::Vector3d centre(bend_radius * std::sin(phi), 0, bend_radius * (1 - std::cos(phi)));
    const Eigen::Vector3d inward(-std::sin(phi), 0, std::cos(phi));  // towards the bend centre
    const double r = (s == 0 || s == stations - 1) ? 0.0 : interpolate(radii, t);
    const Eigen::Vector3d shift(0, flat_side ? r : 0.0, 0);
    for (int c = 0; c < columns; ++c) {
      const double u = static_cast<double>(c) / segments;
      const double a = 2 * kPi * u;
      // Frame (−inward, y) spans the cross-section; with tangent x-ward, (−inward) × y = tangent.
      mesh.positions.push_back(
          centre + shift + r * (-std::cos(a) * inward + std::sin(a) * Eigen::Vector3d::UnitY()));
      mesh.uvs.emplace_back(u, t);
    }
  }
  // Stations advance along the tangent; around the section the direction is (inward-ish) → y:
  // (around) × (along) points outward, hence the same winding as revolve.
  add_grid(mesh, 0, stations, columns);
  drop_degenerate(mesh);
  return mesh;
}

double bent_tube_volume(double bend_radius, double arc_angle, const std::vector<double>& radii,
                        int stations) {
  // Piecewise-linear radius between the mesh stations, integrated exactly per interval.
  const double ds = bend_radius * arc_angle / (stations - 1);
  double v = 0;
  for (int s = 0; s + 1 < stations; ++s) {
    const double t0 = static_cast<double>(s) / (stations - 1);
    const double t1 = static_cast<double>(s + 1) / (stations - 1);
    const double r0 = s == 0 ? 0.0 : interpolate(radii, t0);
    const double r1 = s + 1 == stations - 1 ? 0.0 : interpolate(radii, t1);
    v += kPi * ds * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
  }
  return v;
}

double volume(const Mesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles) {
    v += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]]));
  }
  return v / 6.0;
}

int open_edge_count(const Mesh& mesh, double weld_tolerance) {
  std::map<std::tuple<long, long, long>, int> index_of;
  std::vector<int> welded(mesh.positions.size());
  const double q = 1.0 / std::max(weld_tolerance, 1e-12);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d& p = mesh.positions[i];
    const auto key =
        std::make_tuple(std::lround(p.x() * q), std::lround(p.y() * q), std::lround(p.z() * q));
    welded[i] = index_of.emplace(key, static_cast<int>(index_of.size())).first->second;
  }
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{welded[t[k]], welded[t[(k + 1) % 3]]}];
  }
  int open = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (count != 1 || back != 1) ++open;
  }
  return open;
}

Eigen::Vector3d bounds_min(const Mesh& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  for (const auto& p : mesh.positions) lo = lo.cwiseMin(p);
  return lo;
}

Eigen::Vector3d bounds_max(const Mesh& mesh) {
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  for (const auto& p : mesh.positions) hi = hi.cwiseMax(p);
  return hi;
}

std::string to_obj(const Mesh& mesh) {
  const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh);
  std::ostringstream out;
  out.precision(7);
  for (const auto& p : mesh.positions) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& uv : mesh.uvs) out << "vt " << uv.x() << ' ' << uv.y() << '\n';
  for (const auto& n : normals) out << "vn " << n.x() << ' ' << n.y() << ' ' << n.z() << '\n';
  for (const auto& t : mesh.triangles) {
    out << 'f';
    for (int k : t) out << ' ' << k + 1 << '/' << k + 1 << '/' << k + 1;
    out << '\n';
  }
  return out.str();
}

}  // namespace icub::sim
