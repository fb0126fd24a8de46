// Personal products of the iCWT set: hairbrush, hair claw clip, folded sunglasses, a cut flower
// and an oven glove. Builders get the proportions right; build_parts fits them to the size.
#include <algorithm>
#include <cmath>

#include "shape_builder.hpp"

namespace icub::sim {
namespace {

// A paddle hairbrush lying on its back: a handle along −x, an oval head on +x with a cushion and
// a grid of bristles standing up from it.
Parts hairbrush(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double head_l = b.param("head_length") * l;
  const double base_h = 0.35 * h;
  const double cx = l / 2 - head_l / 2;
  Parts parts{{"head", slab_xy(superellipse(head_l / 2, w / 2, 2.6, b.segments), base_h, 0),
               PartSurface::textured}};
  parts.front().mesh.translate({cx, 0, 0});
  const double handle_l = l - head_l + 0.1 * head_l;
  const double hw = b.param("handle_width") * w;
  Mesh handle = slab_xy(rounded_rect(handle_l, hw, 0.45 * hw, 5), 0.8 * base_h, 0.1 * base_h);
  parts.push_back({"handle", moved(handle, {-l / 2 + handle_l / 2, 0, 0}), PartSurface::textured});
  parts.push_back(
      {"cushion",
       slab_xy(superellipse(0.42 * head_l, 0.42 * w, 2.6, b.segments), 0.12 * h, base_h - 0.001),
       PartSurface::dark});
  parts.back().mesh.translate({cx, 0, 0});
  const int rows = b.count("bristle_rows", 3, 9);
  const int cols = std::max(3, static_cast<int>(std::lround(rows * head_l / w)));
  std::vector<Mesh> bristles;
  const double br = 0.018 * std::min(head_l, w);
  for (int i = 0; i < cols; ++i) {
    for (int j = 0; j < rows; ++j) {
      const double u = (i + 0.5) / cols * 2 - 1, v = (j + 0.5) / rows * 2 - 1;
      if (std::pow(std::abs(u), 2.6) + std::pow(std::abs(v), 2.6) > 0.8) continue;
      const V3 at(cx + u * 0.4 * head_l, v * 0.4 * w, base_h);
      bristles.push_back(moved(cylinder(br, h - base_h, 6), at));
    }
  }
  parts.push_back({"bristles", merged(bristles), PartSurface::detail});
  return parts;
}

// A hair claw clip: arched teeth alternating from two jaws along x, joined by a bar on top.
Parts hairclip(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const int teeth = b.count("teeth", 3, 12);
  const double arch = std::clamp(b.param("arch"), 0.4, 1.0) * kShapePi;
  const double tr = 0.45 * l / (2 * teeth);  // tooth radius
  // An arch of angle `arch` whose chord spans the width and whose top is at the height.
  const double bend = (w / 2 - tr) / std::sin(arch / 2);
  std::vector<double> radii{0, 0.7, 1, 1, 1, 1, 1, 1, 0.7, 0};
  for (double& r : radii) r *= tr;
  std::vector<Mesh> jaws[2];
  for (int k = 0; k < 2 * teeth; ++k) {
    Mesh tooth = bent_tube(bend, arch, radii, 16, 8);
    tooth = turned(turned(tooth, V3::UnitX(), kShapePi), V3::UnitZ(), kShapePi / 2);
    const double x = -l / 2 + tr + (l - 2 * tr) * k / (2 * teeth - 1);
    jaws[k % 2].push_back(moved(tooth, {x, 0, h}));
  }
  Parts parts{{"jaw_front", merged(jaws[0]), PartSurface::textured},
              {"jaw_back", merged(jaws[1]), PartSurface::textured}};
  parts.push_back({"bar", box_at({l, 0.3 * w, 2.2 * tr}, {0, 0, h - tr}), PartSurface::detail});
  parts.push_back(
      {"hinge", cylinder_at(1.3 * tr, 0.98 * l, V3::UnitX(), {0, 0, h - 1.3 * tr}, b.segments / 2),
       PartSurface::detail});
  return parts;
}

// Folded sunglasses standing on their frame: two tinted lenses in rims joined by a bridge, and
// the two temples folded behind the frame; `lens_round` from rounded-square (0) to round (1).
Parts sunglasses(const ShapeBuilder& b) {
  const double d = b.x(), w = b.y(), h = b.z();
  const double bridge = b.param("bridge") * w;
  const double lens_w = (w - bridge) / 2 - 0.06 * w;
  const double power = 2 + 6 * (1 - std::clamp(b.param("lens_round"), 0.0, 1.0));
  const double frame_t = 0.12 * d;
  const double x_front = d / 2 - frame_t / 2;
  Parts parts;
  std::vector<Mesh> rims, lenses;
  for (int side : {1, -1}) {
    const double yc = side * (bridge / 2 + lens_w / 2 + 0.02 * w);
    auto outline = [&](double a, double c) {
      std::vector<V2> o = superellipse(a, c, power, b.segments);
      for (V2& p : o) p += V2(yc, h / 2);
      return o;
    };
    rims.push_back(slab_yz(outline(lens_w / 2 + 0.025 * w, h / 2), frame_t, x_front));
    lenses.push_back(
        slab_yz(outline(lens_w / 2, 0.44 * h), 0.5 * frame_t, x_front + 0.5 * frame_t));
  }
  parts.push_back({"frame", merged(rims), PartSurface::textured});
  parts.push_back({"lenses", merged(lenses), PartSurface::clear});
  parts.push_back(
      {"bridge", cylinder_at(0.05 * h, bridge + 0.04 * w, V3::UnitY(), {x_front, 0, 0.72 * h}, 12),
       PartSurface::textured});
  const double temple_t = 0.06 * h;
  for (int side : {1, -1}) {
    const double z = side > 0 ? 0.04 * h : 0.12 * h;  // folded, resting on the table
    const double x = -d / 2 + temple_t + (side > 0 ? 0.0 : 0.3 * d);
    parts.push_back({side > 0 ? "temple_left" : "temple_right",
                     box_at({temple_t, 0.92 * w, 0.08 * h}, {x, -side * 0.02 * w, z}),
                     PartSurface::textured});
    parts.push_back({side > 0 ? "hinge_left" : "hinge_right",
                     box_at({d - frame_t - temple_t + 0.002, 0.04 * w, 0.09 * h},
                            {(x + x_front) / 2, side * 0.46 * w, z}),
                     PartSurface::metal});
  }
  return parts;
}

// A cut flower lying on the table: a stem along x with leaves, and at +x a bloom facing up:
// `petals` petals cupped around a domed heart with a dark centre.
Parts flower(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double bloom_r = w / 2;
  const double stem_r = std::min(0.06 * bloom_r, 0.2 * h);
  const double bloom_x = l / 2 - bloom_r;
  const double stem_l = bloom_x + l / 2;
  Parts parts{{"stem",
               cylinder_at(stem_r, stem_l, V3::UnitX(), {-l / 2 + stem_l / 2, 0, stem_r}, 12),
               PartSurface::detail}};
  const int leaves = b.count("leaves", 1, 4);
  std::vector<Mesh> leaf_meshes;
  for (int k = 0; k < leaves; ++k) {
    const double side = k % 2 == 0 ? 1 : -1;
    const double x = -l / 2 + (0.15 + 0.5 * k / leaves) * stem_l;
    Mesh leaf = turned(ellipsoid_at({0.12 * l, 0.18 * w, 0.08 * h}, {0, 0, 0}, 16), V3::UnitZ(),
                       side * 0.5);
    leaf_meshes.push_back(moved(leaf, {x + 0.1 * l, side * 0.12 * w, 0.08 * h}));
  }
  parts.push_back({"leaves", merged(leaf_meshes), PartSurface::detail});
  const int petals = b.count("petals", 3, 12);
  const double heart_r = std::clamp(b.param("heart"), 0.2, 0.5) * bloom_r;
  std::vector<Mesh> petal_meshes;
  for (int k = 0; k < petals; ++k) {
    // A petal from a quarter of the bloom's radius out to its rim, its tip raised by 17° (the
    // bloom is a shallow cup), turned to its place around the heart.
    const double length = 0.75 * bloom_r;
    Mesh petal = ellipsoid_at({length / 2, std::min(0.5 * length, 2.6 * length / petals), 0.12 * h},
                              {0.25 * bloom_r + length / 2, 0, 0}, 16);
    petal = moved(turned(petal, V3::UnitY(), -0.3), {0, 0, 0.12 * h});
    petal_meshes.push_back(
        moved(turned(petal, V3::UnitZ(), 2 * kShapePi * k / petals), {bloom_x, 0, 0}));
  }
  parts.push_back({"petals", merged(petal_meshes), PartSurface::textured});
  parts.push_back({"heart",
                   flat_bottomed_ellipsoid({heart_r, heart_r, 0.55 * h}, 0.3,
                                           {bloom_x, 0, 0.3 * 0.55 * h}, b.segments / 2),
                   PartSurface::textured});
  parts.push_back(
      {"centre",
       ellipsoid_at({0.35 * heart_r, 0.35 * heart_r, 0.12 * h}, {bloom_x, 0, 0.62 * h}, 16),
       PartSurface::dark});
  return parts;
}

// An oven glove lying flat: a mitten with a thumb splayed to +y and a cuff at −x.
Parts ovenglove(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double cuff = std::clamp(b.param("cuff"), 0.05, 0.4) * l;
  const double hand_w = 0.72 * w;
  const double hand_l = l - cuff;
  // The mitten: a rectangle with its +x end rounded to a half disc.
  std::vector<V2> mitten;
  const double rr = hand_w / 2;
  mitten.emplace_back(-hand_l / 2, -rr);
  for (int k = 0; k <= 12; ++k) {
    const double a = -kShapePi / 2 + kShapePi * k / 12;
    mitten.emplace_back(hand_l / 2 - rr + rr * std::cos(a), rr * std::sin(a));
  }
  mitten.emplace_back(-hand_l / 2, rr);
  const double y_off = -(w - hand_w) / 2;
  Parts parts{{"mitten", moved(slab_xy(mitten, h, 0), {-l / 2 + cuff + hand_l / 2, y_off, 0}),
               PartSurface::textured}};
  const double thumb_l = b.param("thumb_length") * hand_l;
  const double angle = std::clamp(b.param("thumb_angle"), 0.2, 1.0);
  Mesh thumb = slab_xy(rounded_rect(thumb_l, 0.36 * hand_w, 0.17 * hand_w, 6), 0.85 * h, 0.075 * h);
  thumb = turned(thumb, V3::UnitZ(), angle);
  const double tx = -l / 2 + cuff + 0.3 * hand_l;
  parts.push_back({"thumb",
                   moved(thumb, {tx + 0.5 * thumb_l * std::cos(angle),
                                 y_off + 0.3 * hand_w + 0.4 * thumb_l * std::sin(angle), 0}),
                   PartSurface::textured});
  parts.push_back(
      {"cuff",
       box_at({cuff + 0.005, 0.95 * hand_w, 1.05 * h}, {-l / 2 + cuff / 2, y_off, 0.525 * h}),
       PartSurface::detail});
  std::vector<double> radii(10, 0.04 * h + 0.001);
  radii.front() = radii.back() = 0;
  Mesh loop =
      turned(bent_tube(0.08 * hand_w, 1.4 * kShapePi, radii, 16, 8), V3::UnitX(), kShapePi / 2);
  parts.push_back(
      {"loop", moved(turned(loop, V3::UnitZ(), -kShapePi / 2), {-l / 2 + 0.004, y_off, 0.6 * h}),
       PartSurface::detail});
  return parts;
}

}  // namespace

std::vector<ShapeEntry> personal_product_shapes() {
  return {
      {"hairbrush",
       {{"head_length", 0.42}, {"handle_width", 0.45}, {"bristle_rows", 5}},
       hairbrush},
      {"hairclip", {{"teeth", 6}, {"arch", 0.75}}, hairclip},
      {"sunglasses", {{"bridge", 0.12}, {"lens_round", 0.5}}, sunglasses},
      {"flower", {{"petals", 6}, {"heart", 0.35}, {"leaves", 2}}, flower},
      {"ovenglove", {{"cuff", 0.2}, {"thumb_length", 0.45}, {"thumb_angle", 0.6}}, ovenglove},
  };
}

}  // namespace icub::sim
