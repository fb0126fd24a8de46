// Procedural meshes — closed, outward-oriented triangle surfaces with texture coordinates,
// generated in memory for the object catalogue and written as OBJ text for the MuJoCo VFS.
//
// Generators (all in metres, +z up, object frame):
//   - revolve(profile):   surface of revolution of a (radius, z) polyline about the z axis whose
//                         first and last points lie on the axis (bottles, cans, cups with a real
//                         cavity: the profile runs up the outer wall and back down the inner one).
//                         u = angle / 2π, v = normalised arc length along the profile.
//   - ellipsoid(radii):   a UV ellipsoid (revolved half circle, scaled in y).
//   - box(size):          an axis-aligned box centred at the origin; every face maps the whole
//                         texture (a carton or book shows its label on every side).
//   - extrude(polygon):   a star-shaped polygon in the x-z plane extruded along y (toy car body,
//                         hammer head); u, v = the polygon's normalised x, z on the sides.
//   - bent_tube(...):     a tube of varying radius along a circular arc in the x-z plane, closed
//                         at both ends (banana, mug handle); u around, v along the arc.
// Every vertex carries one uv, so seams duplicate positions; `open_edge_count` welds by position
// before checking that every edge is shared by exactly two triangles. MuJoCo 2.2 collides a mesh
// through its convex hull: concave shapes (cups, bananas) keep their hull for contacts, documented
// in object_catalogue.hpp.
//
//   Mesh m = revolve({{0, 0}, {0.03, 0}, {0.03, 0.2}, {0, 0.2}}, 32);  // a closed can
//   std::string obj = to_obj(m);                                         // "v ... vt ... f ..."
//   double v = volume(m);                                                // ≈ π·0.03²·0.2
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace icub::sim {

struct Mesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector2d> uvs;           // one per position
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside

  // Appends another mesh (a disjoint closed part) to this one.
  void append(const Mesh& other);
  void translate(const Eigen::Vector3d& offset);
  // Rotates about the origin by a rotation matrix.
  void rotate(const Eigen::Matrix3d& rotation);
  void scale(const Eigen::Vector3d& factors);
};

// A point of a revolution profile: distance from the z axis and height.
struct ProfilePoint {
  double radius = 0;
  double z = 0;
};

// Surface of revolution; `profile` must start and end on the axis (radius 0) with all other radii
// positive. Throws icub::Error (field "profile") otherwise. `segments` ≥ 3 around the axis.
Mesh revolve(const std::vector<ProfilePoint>& profile, int segments);

// Volume enclosed by revolving the polyline profile exactly (sum of frusta, Pappus); the mesh
// with n segments encloses n·sin(2π/n)/(2π) of it.
double revolved_volume(const std::vector<ProfilePoint>& profile);

// Ellipsoid with semi-axes `radii` centred at the origin.
Mesh ellipsoid(const Eigen::Vector3d& radii, int rings, int segments);

// Box with full extents `size` centred at the origin.
Mesh box(const Eigen::Vector3d& size);

// Extrusion along y (from −width/2 to +width/2) of a polygon given counter-clockwise in the x-z
// plane (seen from −y, x right and z up); it must be star-shaped about its vertex centroid.
Mesh extrude(const std::vector<Eigen::Vector2d>& polygon_xz, double width);

// Bent tube: the axis is an arc of radius `bend_radius` in the x-z plane spanning `arc_angle`
// radians, centred on the +z axis at height bend_radius (the arc's lowest point at the origin,
// symmetric in x). The tube radius at stations t ∈ [0, 1] is interpolated from `radii` (at least 3
// values, first and last 0 so the ends close). `arc_angle` → 0 is not allowed (use revolve).
// With `flat_side`, every section is shifted along +y by its radius, so the −y extremes of all
// sections lie on y = 0 (a banana lying on its side touches the table along its length); the
// shear keeps the volume.
Mesh bent_tube(double bend_radius, double arc_angle, const std::vector<double>& radii, int stations,
               int segments, bool flat_side = false);

// Exact volume of a bent tube: ∫ π r(s)² ds along the arc (valid while r < bend_radius).
double bent_tube_volume(double bend_radius, double arc_angle, const std::vector<double>& radii,
                        int stations);

// Signed enclosed volume (positive for outward-oriented closed meshes).
double volume(const Mesh& mesh);
// Edges (after welding positions closer than `weld_tolerance`) not shared by exactly two
// triangles, counting an edge used twice in the same direction as open (inconsistent winding).
int open_edge_count(const Mesh& mesh, double weld_tolerance = 1e-9);
// Axis-aligned bounds.
Eigen::Vector3d bounds_min(const Mesh& mesh);
Eigen::Vector3d bounds_max(const Mesh& mesh);

// Wavefront OBJ text (v, vt, vn with one shared index per corner); MuJoCo 2.2 reads it from the
// VFS.
std::string to_obj(const Mesh& mesh);

}  // namespace icub::sim
