// ShapeBuilder — what a shape builder sees (the spec, its size and parameters) and the mesh
// pieces the builders share (placed cylinders, ellipsoids, boxes, slabs from 2-D outlines).
// Private to sim/src/objects: object_shapes.cpp keeps the registry, the product builders live in
// *_products.cpp, each file exporting its shapes as ShapeEntry lists.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "sim/objects/object_shapes.hpp"

namespace icub::sim {

inline constexpr double kShapePi = std::numbers::pi;
using Parts = std::vector<ObjectPart>;
using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

struct ShapeBuilder {
  const ObjectSpec& spec;
  int segments = 32;
  double x() const { return spec.size.x(); }
  double y() const { return spec.size.y(); }
  double z() const { return spec.size.z(); }
  // The spec's value of a parameter, or the shape's default.
  double param(const std::string& key) const;
  // A parameter rounded to a whole count within [lo, hi].
  int count(const std::string& key, int lo, int hi) const;
};

struct ShapeEntry {
  std::string name;
  std::map<std::string, double> defaults;
  std::function<Parts(const ShapeBuilder&)> build;
};

// The product shapes of the iCWT categories, by family.
std::vector<ShapeEntry> desk_product_shapes();      // cellphone, mouse, pencilcase, ringbinder,
                                                    // remote, wallet
std::vector<ShapeEntry> bottle_product_shapes();    // perfume, glass, soapdispenser, bodylotion,
                                                    // sodabottle, sprayer, squeezer
std::vector<ShapeEntry> personal_product_shapes();  // hairbrush, hairclip, sunglasses, flower,
                                                    // ovenglove

Mesh moved(Mesh m, const V3& offset);
Mesh turned(Mesh m, const V3& axis, double angle);
// A closed cylinder along z from 0 to `height`.
Mesh cylinder(double radius, double height, int segments);
// A cylinder along `axis` centred at `centre`.
Mesh cylinder_at(double radius, double length, const V3& axis, const V3& centre, int segments);
Mesh ellipsoid_at(const V3& radii, const V3& centre, int segments);
Mesh box_at(const V3& size, const V3& centre);
// An ellipsoid whose cap below centre.z − cut·radii.z is cut off by a flat base.
Mesh flat_bottomed_ellipsoid(const V3& radii, double cut, const V3& centre, int segments);

// Outlines, counter-clockwise, centred at the origin.
std::vector<V2> rounded_rect(double width, double height, double corner, int corner_points);
// |x/a|^p + |y/b|^p = 1: p = 2 an ellipse, large p a rounded rectangle.
std::vector<V2> superellipse(double a, double b, double power, int points);
// A slab from an outline in the x-y plane, `thickness` along z from z0 (the top face maps the
// whole texture).
Mesh slab_xy(const std::vector<V2>& outline, double thickness, double z0);
// A slab from an outline in the y-z plane (points are (y, z)), `thickness` along x centred at x0
// (the front and back faces map the whole texture).
Mesh slab_yz(const std::vector<V2>& outline, double thickness, double x0);
// A solid of revolution, then scaled in x and y (flat bottles).
Mesh revolved(const std::vector<ProfilePoint>& profile, int segments, double sx, double sy);
// Several closed meshes as one part.
Mesh merged(const std::vector<Mesh>& meshes);

}  // namespace icub::sim
