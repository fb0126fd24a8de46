#include "sim/objects/object_shapes.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "common/error.hpp"
#include "shape_builder.hpp"

namespace icub::sim {
namespace {

constexpr double kPi = kShapePi;

// A banana-like tapered arc lying on its side: chord `chord` along x, the arc's middle at the
// origin and its tips at (±chord/2, −sag, 0), thickness `diameter`; the thin end (stem) at +x.
Mesh banana_tube(double chord, double sag, double diameter, int segments) {
  const double bend = (chord * chord / 4 + sag * sag) / (2 * sag);
  const double arc = 2 * std::atan2(chord / 2, bend - sag);
  std::vector<double> radii{0,    0.55, 0.85, 0.97, 1.0,  1.0,  1.0,
                            0.97, 0.9,  0.75, 0.45, 0.28, 0.25, 0};
  for (double& r : radii) r *= diameter / 2;
  // Built in the x-z plane (tips up); turning +90° about x lays it down with the tips at −y.
  const int around = std::max(8, segments / 8 * 4);  // a multiple of 4: a seam line at the bottom
  return turned(bent_tube(bend, arc, radii, 3 * segments / 2, around, true), V3::UnitX(), kPi / 2);
}

Parts bottle(const ShapeBuilder& b) {
  const double h = b.z();
  const double r = std::min(b.x(), b.y()) / 2;
  const double nr = b.param("neck_radius") * r;
  const double hs = b.param("shoulder") * h;
  const double hn = b.param("neck") * h;
  const double hc = b.param("cap_height") * h;
  std::vector<ProfilePoint> body{{0, 0}, {0.9 * r, 0}, {r, 0.03 * h}, {r, hs}};
  for (int k = 1; k < 6; ++k) {
    const double t = k / 6.0;
    const double w = 0.5 * (1 + std::cos(kPi * t));  // 1 → 0 along the shoulder
    body.push_back({nr + (r - nr) * w, hs + (hn - hs) * t});
  }
  body.push_back({nr, hn});
  body.push_back({nr, h - hc + 0.002});
  body.push_back({0, h - hc + 0.002});
  const double cr = std::min(1.15 * nr, r);
  return {{"body", revolve(body, b.segments), PartSurface::textured},
          {"cap", revolve({{0, h - hc}, {cr, h - hc}, {cr, h}, {0, h}}, b.segments),
           PartSurface::detail}};
}

Parts mug(const ShapeBuilder& b) {
  const double h = b.z();
  const double r = b.y() / 2;
  const double wall = b.param("wall");
  const double rt = b.param("handle_radius");
  const double rb = r * (1 - std::clamp(b.param("taper"), 0.0,
                                        0.4));  // the foot's radius: tapered cups are narrower
  const double reach = b.x() - b.y();
  if (reach < 2.5 * rt)
    throw Error("the handle needs size.x > size.y + 2.5 handle radii").field("size");
  Parts parts{
      {"cup",
       revolve({{0, 0}, {rb, 0}, {r, h}, {r - wall, h}, {rb - wall, wall}, {0, wall}}, b.segments),
       PartSurface::textured}};
  const double bend = std::min(reach - rt + wall / 2, h / 2 - rt);
  std::vector<double> radii(12, rt);
  radii.front() = radii.back() = 0;
  Mesh handle = bent_tube(bend, kPi, radii, b.segments, b.segments / 2);
  handle = turned(handle, V3::UnitY(), -kPi / 2);  // the U opens towards −x, into the wall
  parts.push_back({"handle", moved(handle, {r + reach - rt, 0, h / 2}), PartSurface::detail});
  return parts;
}

Parts carton(const ShapeBuilder& b) {
  return {{"box", box_at(b.spec.size, {0, 0, b.z() / 2}), PartSurface::textured}};
}

Parts can(const ShapeBuilder& b) {
  const double h = b.z();
  const double r = std::min(b.x(), b.y()) / 2;
  const double rim = std::min(0.006, 0.06 * h);
  return {{"can",
           revolve({{0, 0.3 * rim},
                    {0.88 * r, 0},
                    {r, rim},
                    {r, h - rim},
                    {0.92 * r, h},
                    {0.86 * r, h - 0.4 * rim},
                    {0, h - 0.4 * rim}},
                   b.segments),
           PartSurface::textured}};
}

Parts ball(const ShapeBuilder& b) {
  return {{"ball", ellipsoid_at(b.spec.size / 2, {0, 0, b.z() / 2}, b.segments),
           PartSurface::textured}};
}

Parts toy_car(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double wr = b.param("wheel_radius") * h;
  const double ww = 0.18 * w;
  const double bw = b.param("body_width") * w;
  const double c = 0.45 * wr;              // ground clearance
  const double belt = c + 0.55 * (h - c);  // belt line (bonnet height)
  const std::vector<Eigen::Vector2d> body{{-0.5 * l, c + 0.1 * (belt - c)},
                                          {-0.46 * l, c},
                                          {0.46 * l, c},
                                          {0.5 * l, c + 0.15 * (belt - c)},
                                          {0.5 * l, belt - 0.1 * (belt - c)},
                                          {0.47 * l, belt},
                                          {0.22 * l, belt},
                                          {0.08 * l, h},
                                          {-0.28 * l, h},
                                          {-0.4 * l, belt},
                                          {-0.48 * l, belt}};
  const double gap = h - belt;
  const std::vector<Eigen::Vector2d> windows{{0.18 * l, belt + 0.1 * gap},
                                             {0.07 * l, h - 0.14 * gap},
                                             {-0.26 * l, h - 0.14 * gap},
                                             {-0.36 * l, belt + 0.1 * gap}};
  Parts parts{{"body", extrude(body, bw), PartSurface::textured},
              {"windows", extrude(windows, bw + 0.004), PartSurface::dark}};
  const char* names[4] = {"wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"};
  for (int k = 0; k < 4; ++k) {
    const V3 centre((k < 2 ? 0.31 : -0.31) * l, (k % 2 == 0 ? 1 : -1) * (w - ww) / 2, wr);
    parts.push_back(
        {names[k], cylinder_at(wr, ww, V3::UnitY(), centre, b.segments), PartSurface::dark});
  }
  return parts;
}

Parts banana(const ShapeBuilder& b) {
  const double d = b.z();
  return {{"banana",
           banana_tube(b.x() - 0.3 * d, std::max(0.2 * d, b.y() - 0.6 * d), d, b.segments),
           PartSurface::textured}};
}

Parts book(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double ct = std::min(b.param("cover"), h / 4);
  return {{"cover_bottom", box_at({l, w, ct}, {0, 0, ct / 2}), PartSurface::textured},
          {"cover_top", box_at({l, w, ct}, {0, 0, h - ct / 2}), PartSurface::textured},
          {"spine", box_at({ct, w, h}, {-l / 2 + ct / 2, 0, h / 2}), PartSurface::textured},
          {"pages",
           box_at({l - ct - 0.004, w - 0.006, h - 2 * ct + 0.0005}, {ct / 2 - 0.002, 0, h / 2}),
           PartSurface::detail}};
}

Parts duck(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double rh = std::min(0.22 * l, 0.25 * h);
  const V3 head(0.12 * l, 0, h - rh);
  return {
      {"body",
       flat_bottomed_ellipsoid({0.42 * l, 0.5 * w, 0.34 * h}, 0.6, {-0.06 * l, 0, 0.3 * h},
                               b.segments),
       PartSurface::textured},
      {"head", ellipsoid_at({rh, rh, rh}, head, b.segments), PartSurface::textured},
      {"beak",
       ellipsoid_at({0.5 * rh, 0.4 * rh, 0.15 * rh}, head + V3(0.95 * rh, 0, -0.15 * rh),
                    b.segments),
       PartSurface::detail},
      {"eye_l", ellipsoid_at(V3::Constant(0.13 * rh), head + V3(0.7 * rh, 0.5 * rh, 0.35 * rh), 12),
       PartSurface::dark},
      {"eye_r",
       ellipsoid_at(V3::Constant(0.13 * rh), head + V3(0.7 * rh, -0.5 * rh, 0.35 * rh), 12),
       PartSurface::dark},
      {"tail",
       moved(turned(ellipsoid_at({0.12 * l, 0.2 * w, 0.08 * h}, {0, 0, 0}, b.segments), V3::UnitY(),
                    0.6),
             {-0.46 * l, 0, 0.42 * h}),
       PartSurface::textured}};
}

Parts hammer(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double hx = 0.09 * l;  // head thickness along the handle
  const double rs = b.param("handle_radius") * h / 2;
  Parts parts{{"head", box_at({hx, w, h}, {l / 2 - hx / 2, 0, h / 2}), PartSurface::dark},
              {"shaft", cylinder_at(rs, 0.62 * l, V3::UnitX(), {0.02 * l, 0, h / 2}, b.segments),
               PartSurface::textured},
              {"grip", cylinder_at(h / 2, 0.34 * l, V3::UnitX(), {-0.33 * l, 0, h / 2}, b.segments),
               PartSurface::detail}};
  return parts;
}

Parts bananas(const ShapeBuilder& b) {
  // Three bananas lying side by side, nested, joined at a crown at the +x end.
  const double d = b.z();
  const double chord = b.x() - 0.3 * d;
  const double sag = std::max(0.2 * d, b.y() - 2.4 * d);
  Parts parts;
  const double lengths[3] = {1.0, 0.95, 0.9};
  for (int k = 0; k < 3; ++k) {
    Mesh m = banana_tube(chord * lengths[k], sag * lengths[k], d, b.segments);
    m.translate({chord * (1 - lengths[k]) / 2, 0.9 * d * k, 0});
    parts.push_back({"banana_" + std::to_string(k + 1), m, PartSurface::textured});
  }
  parts.push_back(
      {"crown", ellipsoid_at({0.35 * d, 1.1 * d, 0.3 * d}, {chord / 2, 0.9 * d - sag, 0.5 * d}, 16),
       PartSurface::detail});
  return parts;
}

Parts octopus(const ShapeBuilder& b) {
  const double l = b.x(), h = b.z();
  const V3 head(0, 0, 0.62 * h);
  Parts parts{
      {"head", ellipsoid_at({0.24 * l, 0.24 * b.y(), 0.38 * h}, head, b.segments),
       PartSurface::textured},
      {"eye_l", ellipsoid_at(V3::Constant(0.035 * l), head + V3(0.22 * l, 0.08 * l, 0), 12),
       PartSurface::dark},
      {"eye_r", ellipsoid_at(V3::Constant(0.035 * l), head + V3(0.22 * l, -0.08 * l, 0), 12),
       PartSurface::dark}};
  const double rt = 0.05 * l;
  const double rho = 0.22 * l;
  const double bend = (0.5 * l - rho - rt) / std::sin(0.42 * kPi);
  std::vector<double> radii{0, 1, 1, 0.9, 0.75, 0.6, 0.45, 0.3, 0};
  for (double& r : radii) r *= rt;
  for (int k = 0; k < 8; ++k) {
    Mesh t = bent_tube(bend, 0.84 * kPi, radii, b.segments, b.segments / 2);
    t.translate({rho, 0, rt});
    parts.push_back({"tentacle_" + std::to_string(k + 1),
                     turned(t, V3::UnitZ(), k * kPi / 4 + kPi / 8), PartSurface::textured});
  }
  return parts;
}

Parts pig(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double rh = 0.3 * h;
  const V3 head(0.3 * l, 0, 0.62 * h);
  Parts parts{
      {"body", ellipsoid_at({0.36 * l, 0.5 * w, 0.33 * h}, {-0.06 * l, 0, 0.58 * h}, b.segments),
       PartSurface::textured},
      {"head", ellipsoid_at(V3::Constant(rh), head, b.segments), PartSurface::textured},
      {"snout",
       cylinder_at(0.45 * rh, 0.12 * l, V3::UnitX(), head + V3(0.95 * rh, 0, -0.1 * rh),
                   b.segments),
       PartSurface::detail},
      {"ear_l",
       ellipsoid_at({0.2 * rh, 0.3 * rh, 0.35 * rh}, head + V3(-0.1 * rh, 0.55 * rh, 0.85 * rh),
                    12),
       PartSurface::detail},
      {"ear_r",
       ellipsoid_at({0.2 * rh, 0.3 * rh, 0.35 * rh}, head + V3(-0.1 * rh, -0.55 * rh, 0.85 * rh),
                    12),
       PartSurface::detail},
      {"eye_l", ellipsoid_at(V3::Constant(0.1 * rh), head + V3(0.8 * rh, 0.4 * rh, 0.35 * rh), 12),
       PartSurface::dark},
      {"eye_r", ellipsoid_at(V3::Constant(0.1 * rh), head + V3(0.8 * rh, -0.4 * rh, 0.35 * rh), 12),
       PartSurface::dark}};
  const char* names[4] = {"leg_fl", "leg_fr", "leg_rl", "leg_rr"};
  for (int k = 0; k < 4; ++k) {
    const V3 at((k < 2 ? 0.18 : -0.26) * l, (k % 2 == 0 ? 0.26 : -0.26) * w, 0);
    parts.push_back(
        {names[k], moved(cylinder(0.09 * l, 0.4 * h, b.segments), at), PartSurface::detail});
  }
  return parts;
}

Parts sponge(const ShapeBuilder& b) {
  const double h = b.z();
  const double top = b.param("scourer") * h;
  return {{"sponge", box_at({b.x(), b.y(), h - top}, {0, 0, (h - top) / 2}), PartSurface::textured},
          {"scourer", box_at({b.x(), b.y(), top}, {0, 0, h - top / 2}), PartSurface::detail}};
}

Parts turtle(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double a = 0.38 * l;
  const double rim = 0.28 * h;
  std::vector<ProfilePoint> shell{{0, rim}, {a, rim}};
  for (int k = 1; k < 8; ++k) {
    const double t = kPi / 2 * k / 8;
    shell.push_back({a * std::cos(t), rim + (h - rim) * std::sin(t)});
  }
  shell.push_back({0, h});
  Mesh dome = revolve(shell, b.segments);
  dome.scale({1, 0.45 * w / a, 1});
  Parts parts{
      {"shell", dome, PartSurface::textured},
      {"belly", ellipsoid_at({0.36 * l, 0.4 * w, 0.14 * h}, {0, 0, 0.3 * h}, b.segments),
       PartSurface::detail},
      {"head", ellipsoid_at({0.12 * l, 0.1 * w, 0.11 * h}, {0.42 * l, 0, 0.32 * h}, b.segments),
       PartSurface::detail},
      {"tail", ellipsoid_at({0.08 * l, 0.04 * w, 0.05 * h}, {-0.42 * l, 0, 0.2 * h}, 12),
       PartSurface::detail}};
  const char* names[4] = {"leg_fl", "leg_fr", "leg_rl", "leg_rr"};
  for (int k = 0; k < 4; ++k) {
    const V3 at((k < 2 ? 0.24 : -0.24) * l, (k % 2 == 0 ? 0.38 : -0.38) * w, 0.12 * h);
    parts.push_back({names[k], ellipsoid_at({0.1 * l, 0.1 * w, 0.12 * h}, at, b.segments / 2),
                     PartSurface::detail});
  }
  return parts;
}

const std::vector<ShapeEntry>& registry() {
  static const std::vector<ShapeEntry> shapes{
      {"bottle",
       {{"neck_radius", 0.35}, {"shoulder", 0.6}, {"neck", 0.8}, {"cap_height", 0.08}},
       bottle},
      {"mug", {{"wall", 0.005}, {"handle_radius", 0.006}, {"taper", 0}}, mug},
      {"box", {}, carton},
      {"can", {}, can},
      {"ball", {}, ball},
      {"toy_car", {{"wheel_radius", 0.3}, {"body_width", 0.8}}, toy_car},
      {"banana", {}, banana},
      {"book", {{"cover", 0.002}}, book},
      {"duck", {}, duck},
      {"hammer", {{"handle_radius", 0.55}}, hammer},
      {"bananas", {}, bananas},
      {"octopus", {}, octopus},
      {"pig", {}, pig},
      {"sponge", {{"scourer", 0.25}}, sponge},
      {"turtle", {}, turtle},
  };
  static const std::vector<ShapeEntry> all = [] {
    std::vector<ShapeEntry> out = shapes;
    for (auto family : {desk_product_shapes, bottle_product_shapes, personal_product_shapes}) {
      for (ShapeEntry& e : family()) out.push_back(std::move(e));
    }
    return out;
  }();
  return all;
}

const ShapeEntry& entry(const std::string& shape) {
  for (const ShapeEntry& e : registry()) {
    if (e.name == shape) return e;
  }
  std::string known;
  for (const ShapeEntry& e : registry()) known += (known.empty() ? "" : ", ") + e.name;
  throw Error("unknown shape '" + shape + "' (known: " + known + ")").field("shape");
}

// Scales and moves the parts so that their joint bounding box is exactly spec.size, centred in
// x and y with its bottom at z = 0: builders need only get the proportions right.
void fit_to_size(Parts& parts, const V3& size) {
  V3 lo = V3::Constant(1e300), hi = V3::Constant(-1e300);
  for (const ObjectPart& p : parts) {
    lo = lo.cwiseMin(bounds_min(p.mesh));
    hi = hi.cwiseMax(bounds_max(p.mesh));
  }
  const V3 factors = size.cwiseQuotient(hi - lo);
  const V3 anchor((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, lo.z());
  for (ObjectPart& p : parts) {
    p.mesh.translate(-anchor);
    p.mesh.scale(factors);
  }
}

}  // namespace

const std::vector<std::string>& shape_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const ShapeEntry& e : registry()) out.push_back(e.name);
    return out;
  }();
  return names;
}

const std::map<std::string, double>& shape_defaults(const std::string& shape) {
  return entry(shape).defaults;
}

std::vector<ObjectPart> build_parts(const ObjectSpec& spec, int segments) {
  if (segments < 8) throw Error("at least 8 segments are needed").field("segments");
  Parts parts = entry(spec.shape).build(ShapeBuilder{spec, segments});
  fit_to_size(parts, spec.size);
  return parts;
}

}  // namespace icub::sim
