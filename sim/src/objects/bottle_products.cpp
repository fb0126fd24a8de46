// Bottles, jars and glasses of the iCWT set: perfume, drinking glass, soap dispenser, body
// lotion, soda bottle, trigger sprayer, citrus squeezer. Bodies are solids of revolution (scaled
// flat for perfume and lotion); heads, triggers and spouts are extrusions and cylinders.
#include <algorithm>
#include <cmath>

#include "shape_builder.hpp"

namespace icub::sim {
namespace {

// A bottle body from the foot to the top of the neck: a rounded foot, a straight wall up to
// `shoulder`·h, a smooth shoulder in to the neck radius at `neck`·h, the neck up to `top`.
std::vector<ProfilePoint> bottle_profile(double r, double nr, double shoulder, double neck,
                                         double top) {
  std::vector<ProfilePoint> p{{0, 0}, {0.92 * r, 0}, {r, 0.04 * top}, {r, shoulder}};
  for (int k = 1; k < 6; ++k) {
    const double t = k / 6.0;
    const double w = 0.5 * (1 + std::cos(kShapePi * t));
    p.push_back({nr + (r - nr) * w, shoulder + (neck - shoulder) * t});
  }
  p.push_back({nr, neck});
  p.push_back({nr, top});
  p.push_back({0, top});
  return p;
}

// A flat perfume flacon of tinted glass, a metal collar and a cap: `cap_style` 0 a cylinder,
// 1 a ball, 2 a cube; `corner` rounds the flacon's outline (fraction of its width).
Parts perfume(const ShapeBuilder& b) {
  const double d = b.x(), w = b.y(), h = b.z();
  const double cap_h = b.param("cap_height") * h;
  const double collar_h = 0.06 * h;
  const double body_h = h - cap_h - collar_h;
  Mesh flacon = slab_yz(rounded_rect(w, body_h, b.param("corner") * w, 6), d, 0);
  flacon.translate({0, 0, body_h / 2});
  const double nr = 0.16 * std::min(d, w);
  Parts parts{
      {"flacon", flacon, PartSurface::textured},
      {"collar", moved(cylinder(nr, collar_h + 0.002, b.segments / 2), {0, 0, body_h - 0.001}),
       PartSurface::metal}};
  const int style = b.count("cap_style", 0, 2);
  const double z0 = body_h + collar_h;
  const double cr = std::min(0.3 * w, 0.45 * d);
  Mesh cap = style == 0   ? moved(cylinder(cr, cap_h, b.segments), {0, 0, z0})
             : style == 1 ? ellipsoid_at({cr, cr, cap_h / 2}, {0, 0, z0 + cap_h / 2}, b.segments)
                          : box_at({1.6 * cr, 1.6 * cr, cap_h}, {0, 0, z0 + cap_h / 2});
  parts.push_back({"cap", cap, PartSurface::detail});
  return parts;
}

// A drinking glass: a hollow tapered cylinder with a thick base, all of it see-through (the
// texture's material carries the glass alpha).
Parts drinking_glass(const ShapeBuilder& b) {
  const double h = b.z();
  const double r = std::min(b.x(), b.y()) / 2;
  const double rb = r * (1 - std::clamp(b.param("taper"), 0.0, 0.4));
  const double wall = std::clamp(b.param("wall"), 0.001, 0.3 * rb);
  const double base = std::clamp(b.param("base"), 0.02, 0.4) * h;
  return {{"glass",
           revolve({{0, 0},
                    {rb, 0},
                    {r, h},
                    {r - wall, h},
                    {rb - wall + (r - rb) * base / h, base},
                    {0, base}},
                   b.segments),
           PartSurface::textured},
          {"rim",
           revolve({{0, h - 0.004},
                    {r + 0.0005, h - 0.004},
                    {r + 0.0005, h},
                    {r - wall - 0.0005, h},
                    {r - wall - 0.0005, h - 0.004},
                    {0, h - 0.004}},
                   b.segments),
           PartSurface::clear}};
}

// A pump head: collar, stem, a cap on top and a spout reaching out along +x to `reach`.
void add_pump(Parts& parts, double z0, double nr, double stem_h, double reach, int segments) {
  parts.push_back({"collar", moved(cylinder(1.25 * nr, 0.5 * stem_h, segments), {0, 0, z0 - 0.002}),
                   PartSurface::detail});
  parts.push_back(
      {"stem", moved(cylinder(0.35 * nr, stem_h + 0.002, 12), {0, 0, z0}), PartSurface::metal});
  const double head_h = 0.6 * stem_h;
  const double top = z0 + stem_h;
  parts.push_back(
      {"head", moved(cylinder(nr, head_h, segments), {0, 0, top}), PartSurface::detail});
  const double spout_r = 0.28 * head_h;
  parts.push_back(
      {"spout", cylinder_at(spout_r, reach, V3::UnitX(), {reach / 2, 0, top + 0.55 * head_h}, 12),
       PartSurface::detail});
}

// A soap dispenser: a round bottle with the label, a pump and a spout forward (size.x is the
// bottle's diameter plus the spout's overhang).
Parts soapdispenser(const ShapeBuilder& b) {
  const double h = b.z();
  const double r = b.y() / 2;
  const double reach = b.x() - r;
  const double pump_h = b.param("pump") * h;
  const double top = h - 1.6 * pump_h;
  const double nr = b.param("neck_radius") * r;
  Parts parts{
      {"bottle",
       revolve(bottle_profile(r, nr, b.param("shoulder") * top, 0.9 * top, top), b.segments),
       PartSurface::textured}};
  add_pump(parts, top, nr, pump_h, reach, b.segments / 2);
  return parts;
}

// A body lotion: a flat oval bottle standing on a flip-top cap (the hinge lid a darker wedge).
Parts bodylotion(const ShapeBuilder& b) {
  const double d = b.x(), w = b.y(), h = b.z();
  const double cap_h = b.param("cap_height") * h;
  const double r = w / 2;
  const double nr = b.param("neck_radius") * r;
  Mesh body = revolved(
      bottle_profile(r, nr, b.param("shoulder") * (h - cap_h), h - cap_h, h - cap_h + 0.002),
      b.segments, d / w, 1);
  const double cr = std::max(nr * 1.3, 0.5 * r);
  Mesh cap = revolved({{0, h - cap_h}, {cr, h - cap_h}, {cr, h}, {0, h}}, b.segments,
                      std::min(1.0, 0.95 * d / (2 * cr)), 1);
  Parts parts{{"bottle", body, PartSurface::textured}, {"cap", cap, PartSurface::detail}};
  parts.push_back(
      {"lid_hinge",
       box_at({0.2 * cr, 1.2 * cr, 0.25 * cap_h}, {-0.5 * std::min(d / 2, cr), 0, h - 0.2 * cap_h}),
       PartSurface::dark});
  return parts;
}

// A PET soda bottle: see-through body with ribs and a waist, a printed wrap label, a neck ring and
// a screw cap.
Parts sodabottle(const ShapeBuilder& b) {
  const double h = b.z();
  const double r = std::min(b.x(), b.y()) / 2;
  const double cap_h = b.param("cap_height") * h;
  const double nr = 0.3 * r;
  const double neck = 0.84 * (h - cap_h);
  const double shoulder = b.param("shoulder") * (h - cap_h);
  const int ribs = b.count("ribs", 0, 6);
  const double waist = b.param("waist");
  std::vector<ProfilePoint> p{{0, 0.02 * h}, {0.6 * r, 0}, {0.95 * r, 0.015 * h}, {r, 0.06 * h}};
  const int steps = 24;
  for (int k = 1; k < steps; ++k) {  // the wall from 6 % of the height up to the shoulder
    const double t = static_cast<double>(k) / steps;
    const double z = 0.06 * h + (shoulder - 0.06 * h) * t;
    double rr = r * (1 - waist * std::sin(kShapePi * t));
    if (ribs > 0) rr -= 0.04 * r * std::max(0.0, std::sin(kShapePi * ribs * 2 * t));
    p.push_back({rr, z});
  }
  for (int k = 0; k < 6; ++k) {
    const double t = k / 6.0;
    const double w = 0.5 * (1 + std::cos(kShapePi * t));
    p.push_back({nr + (r - nr) * w, shoulder + (neck - shoulder) * t});
  }
  p.push_back({nr, neck});
  p.push_back({nr, h - cap_h + 0.002});
  p.push_back({0, h - cap_h + 0.002});
  const double label_lo = 0.3 * shoulder, label_hi = label_lo + b.param("label_height") * shoulder;
  const double lr = 1.01 * r * (1 - waist * 0.5);
  Parts parts{
      {"bottle", revolve(p, b.segments), PartSurface::clear},
      {"label", revolve({{0, label_lo}, {lr, label_lo}, {lr, label_hi}, {0, label_hi}}, b.segments),
       PartSurface::textured},
      {"neck_ring",
       moved(cylinder(1.35 * nr, 0.012 * h, b.segments / 2),
             {0, 0, neck + 0.3 * (h - cap_h - neck)}),
       PartSurface::clear},
      {"cap", moved(cylinder(1.12 * nr, cap_h, b.segments / 2), {0, 0, h - cap_h}),
       PartSurface::detail}};
  return parts;
}

// A trigger sprayer: a bottle with the label, a collar, a head reaching forward over the bottle to
// a nozzle, and a trigger below the head (size.x is the bottle's diameter plus the overhang).
Parts sprayer(const ShapeBuilder& b) {
  const double h = b.z();
  const double r = b.y() / 2;
  const double reach = b.x() - r;
  const double head_h = b.param("head") * h;
  const double top = h - head_h;
  const double nr = b.param("neck_radius") * r;
  Parts parts{{"bottle",
               revolve(bottle_profile(r, nr, b.param("shoulder") * top, 0.93 * top, top + 0.002),
                       b.segments),
               PartSurface::textured},
              {"collar", moved(cylinder(1.2 * nr, 0.25 * head_h, b.segments / 2), {0, 0, top}),
               PartSurface::detail}};
  // The head in the x-z plane: a block over the neck, its top sloping down to the nozzle.
  const double back = -1.1 * nr, front = reach - 0.02 * reach;
  const double z0 = top + 0.15 * head_h;
  const std::vector<V2> head{{back, z0},
                             {front, h - 0.75 * head_h},
                             {front, h - 0.35 * head_h},
                             {0.3 * front, h},
                             {back, h - 0.05 * head_h}};
  parts.push_back({"head", extrude(head, 2.1 * nr), PartSurface::detail});
  parts.push_back({"nozzle",
                   box_at({0.05 * reach + 0.004, 1.4 * nr, 0.32 * head_h},
                          {reach - 0.025 * reach - 0.002, 0, h - 0.55 * head_h}),
                   PartSurface::dark});
  const double tl = b.param("trigger") * head_h;
  const double tx = 0.55 * front;
  const std::vector<V2> trigger{{tx - 0.12 * reach, z0 - 0.02 * head_h},
                                {tx + 0.1 * reach, z0 - tl},
                                {tx + 0.16 * reach, z0 - 0.9 * tl},
                                {tx + 0.08 * reach, z0 + 0.1 * head_h}};
  parts.push_back({"trigger", extrude(trigger, 1.2 * nr), PartSurface::detail});
  return parts;
}

// A citrus squeezer: a dish with a raised rim and a spout on the +x side, a reamer cone in the
// middle with `ribs` ribs, and a tab handle on −x.
Parts squeezer(const ShapeBuilder& b) {
  const double h = b.z();
  const double r = b.y() / 2;
  const double reach = b.x() - 2.17 * r;  // the spout beyond the rim (the handle takes 0.17 r)
  const double dish_h = b.param("dish") * h;
  const double wall = 0.05 * r;
  const double floor_z = 0.3 * dish_h;
  Parts parts{{"dish",
               revolve({{0, 0},
                        {0.7 * r, 0},
                        {r, dish_h},
                        {r - wall, dish_h},
                        {0.7 * r - wall, floor_z},
                        {0, floor_z}},
                       b.segments),
               PartSurface::textured}};
  const double cone_r = 0.42 * r;
  std::vector<ProfilePoint> cone{{0, floor_z - 0.001}, {cone_r, floor_z - 0.001}};
  for (int k = 1; k <= 6; ++k) {
    const double t = k / 7.0;
    cone.push_back({cone_r * (1 - std::pow(t, 1.4)), floor_z + (h - floor_z) * t});
  }
  cone.push_back({0, h});
  parts.push_back({"reamer", revolve(cone, b.segments), PartSurface::detail});
  const int ribs = b.count("ribs", 4, 16);
  std::vector<Mesh> fins;
  const double span = h - floor_z;
  // A fin: the region between a thin core and the cone's surface pushed out by 7 % (convex, as the
  // cone's profile is), standing up to 80 % of the reamer.
  std::vector<V2> fin{{0.05 * cone_r, floor_z}, {1.07 * cone_r, floor_z}};
  for (double t : {0.2, 0.4, 0.6, 0.8})
    fin.emplace_back(cone_r * (1.07 - std::pow(t, 1.4)), floor_z + span * t);
  fin.emplace_back(0.05 * cone_r, floor_z + 0.8 * span);
  for (int k = 0; k < ribs; ++k)
    fins.push_back(turned(extrude(fin, 0.06 * cone_r), V3::UnitZ(), 2 * kShapePi * k / ribs));
  parts.push_back({"ribs", merged(fins), PartSurface::detail});
  if (reach > 0.002) {
    const std::vector<V2> spout{{r - 2 * wall, dish_h - 0.25 * dish_h},
                                {r + reach, dish_h - 0.15 * dish_h},
                                {r + reach, dish_h},
                                {r - 2 * wall, dish_h + 0.05 * dish_h}};
    parts.push_back({"spout", extrude(spout, 0.22 * r), PartSurface::textured});
  }
  parts.push_back({"handle",
                   box_at({0.22 * r, 0.35 * r, 0.08 * dish_h}, {-r - 0.06 * r, 0, 0.92 * dish_h}),
                   PartSurface::textured});
  return parts;
}

}  // namespace

std::vector<ShapeEntry> bottle_product_shapes() {
  return {
      {"perfume", {{"cap_height", 0.22}, {"cap_style", 0}, {"corner", 0.15}}, perfume},
      {"glass", {{"taper", 0.1}, {"wall", 0.0025}, {"base", 0.1}}, drinking_glass},
      {"soapdispenser", {{"neck_radius", 0.3}, {"shoulder", 0.8}, {"pump", 0.12}}, soapdispenser},
      {"bodylotion", {{"neck_radius", 0.4}, {"shoulder", 0.8}, {"cap_height", 0.1}}, bodylotion},
      {"sodabottle",
       {{"cap_height", 0.045},
        {"shoulder", 0.62},
        {"ribs", 3},
        {"waist", 0.04},
        {"label_height", 0.3}},
       sodabottle},
      {"sprayer",
       {{"neck_radius", 0.32}, {"shoulder", 0.62}, {"head", 0.22}, {"trigger", 0.5}},
       sprayer},
      {"squeezer", {{"dish", 0.4}, {"ribs", 8}}, squeezer},
  };
}

}  // namespace icub::sim
