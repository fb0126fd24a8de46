// Desk and pocket products of the iCWT set: phone, mouse, pencil case, ring binder, remote,
// wallet. Builders get the proportions right; build_parts fits the result to the spec's size.
#include <algorithm>
#include <cmath>

#include "shape_builder.hpp"

namespace icub::sim {
namespace {

// A rounded slab with a dark glass screen inset on top, a speaker slit and a camera on the back
// edge: `corner` and `bezel` are fractions of the width.
Parts cellphone(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double corner = b.param("corner") * w;
  const double bezel = b.param("bezel") * w;
  const double glass = 0.08 * h;
  Parts parts{
      {"body", slab_xy(rounded_rect(l, w, corner, 6), h - glass, 0), PartSurface::textured}};
  parts.push_back(
      {"screen",
       slab_xy(rounded_rect(l - 2.4 * bezel, w - 2 * bezel, 0.6 * corner, 5), glass, h - glass),
       PartSurface::dark});
  parts.push_back(
      {"speaker",
       box_at({0.01 * l + 0.002, 0.18 * w, 0.6 * glass}, {l / 2 - 0.6 * bezel, 0, h - 0.5 * glass}),
       PartSurface::detail});
  parts.push_back({"camera",
                   cylinder_at(0.09 * w, 0.05 * h, V3::UnitZ(),
                               {-l / 2 + 0.16 * w, w / 2 - 0.16 * w, 0.025 * h}, 12),
                   PartSurface::metal});
  return parts;
}

// A computer mouse: a flat-bottomed egg, two buttons split at the front and a wheel between them.
Parts mouse(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double cut = 0.35;
  const double rz = h / (1 + cut);
  const V3 centre(0, 0, cut * rz);
  const double bl = b.param("button_length") * l;
  Parts parts{{"body", flat_bottomed_ellipsoid({l / 2, w / 2, rz}, cut, centre, b.segments),
               PartSurface::textured}};
  const double bx = l / 2 - bl / 2 - 0.04 * l;
  auto top_at = [&](double x) {
    const double t = std::clamp(x / (l / 2), -1.0, 1.0);
    return centre.z() + rz * std::sqrt(1 - t * t);
  };
  const double gap = 0.06 * w;
  for (int side : {1, -1}) {
    const double y0 = side * (gap / 2 + 0.17 * w);
    Mesh button =
        ellipsoid_at({bl / 2, 0.17 * w, 0.05 * h}, {bx, y0, top_at(bx) - 0.04 * h}, b.segments / 2);
    parts.push_back({side > 0 ? "button_left" : "button_right", button, PartSurface::detail});
  }
  const double wr = b.param("wheel_radius") * h;
  const double wx = l / 2 - 0.3 * l;
  parts.push_back(
      {"wheel",
       cylinder_at(wr, 0.8 * gap, V3::UnitY(), {wx, 0, top_at(wx) - 0.6 * wr}, b.segments / 2),
       PartSurface::dark});
  return parts;
}

// A soft zipped pencil case: a pillow-like extrusion with a zip along the top and a pull tab.
Parts pencilcase(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double round = b.param("roundness") * std::min(w, h);
  Mesh body = slab_yz(rounded_rect(w, h, round, 6), l, 0);
  body.translate({0, 0, h / 2});
  const double zip_w = 0.07 * w;
  Parts parts{{"case", body, PartSurface::textured},
              {"zip", box_at({0.92 * l, zip_w, 0.03 * h}, {0, 0, h}), PartSurface::dark}};
  const double at = (b.param("pull_at") - 0.5) * 0.85 * l;
  parts.push_back({"pull", box_at({0.12 * l, 1.6 * zip_w, 0.05 * h}, {at, 0, h + 0.01 * h}),
                   PartSurface::metal});
  return parts;
}

// A closed ring binder: two covers and a spine (the texture), a block of sheets, a spine label,
// and the rings of the mechanism showing between the spine and the sheets.
Parts ringbinder(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double ct = std::min(b.param("cover"), h / 6);
  const int rings = b.count("rings", 2, 4);
  const double ring_r = 0.36 * h;
  const double gap = 2.2 * ring_r + 0.004;  // the mechanism's room beside the spine
  Parts parts{
      {"cover_bottom", box_at({l, w, ct}, {0, 0, ct / 2}), PartSurface::textured},
      {"cover_top", box_at({l, w, ct}, {0, 0, h - ct / 2}), PartSurface::textured},
      {"spine", box_at({ct, w, h}, {-l / 2 + ct / 2, 0, h / 2}), PartSurface::textured},
      {"sheets", box_at({l - ct - gap, w - 0.01, 0.7 * (h - 2 * ct)}, {ct / 2 + gap / 2, 0, h / 2}),
       PartSurface::detail},
      {"spine_label",
       box_at({0.002, 0.6 * b.param("label_width") * w, 0.75 * h}, {-l / 2 - 0.001, 0, h / 2}),
       PartSurface::detail},
      {"mechanism",
       box_at({0.5 * gap, 0.8 * w, 0.1 * h}, {-l / 2 + ct + gap / 2, 0, ct + 0.05 * h}),
       PartSurface::metal}};
  std::vector<Mesh> hoops;
  std::vector<double> radii(14, 0.05 * h);
  radii.front() = radii.back() = 0;
  for (int k = 0; k < rings; ++k) {
    const double y = (rings == 1 ? 0 : (k / (rings - 1.0) - 0.5) * 0.6 * w);
    Mesh hoop = turned(bent_tube(ring_r, 1.7 * kShapePi, radii, 24, 8), V3::UnitY(), kShapePi);
    hoops.push_back(moved(hoop, {-l / 2 + ct + gap / 2, y, h / 2 + ring_r}));
  }
  parts.push_back({"rings", merged(hoops), PartSurface::metal});
  return parts;
}

// A TV remote: a rounded slab, a round navigation pad, a red power key and a grid of keys.
Parts remote(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const int rows = b.count("button_rows", 2, 8);
  const int cols = b.count("button_columns", 2, 4);
  const double body_h = 0.85 * h;
  Parts parts{{"body", slab_xy(rounded_rect(l, w, b.param("corner") * w, 6), body_h, 0),
               PartSurface::textured}};
  const double key_h = h - body_h + 0.001;
  parts.push_back({"pad",
                   cylinder_at(0.3 * w, key_h, V3::UnitZ(),
                               {0.18 * l, 0, body_h + key_h / 2 - 0.0005}, b.segments),
                   PartSurface::detail});
  parts.push_back({"power",
                   cylinder_at(0.08 * w, key_h, V3::UnitZ(),
                               {0.42 * l, 0.25 * w, body_h + key_h / 2 - 0.0005}, 12),
                   PartSurface::dark});
  std::vector<Mesh> keys;
  const double pitch_x = 0.5 * l / rows;
  const double pitch_y = 0.75 * w / cols;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const V3 at(-0.05 * l - (r + 0.5) * pitch_x, (c + 0.5 - cols / 2.0) * pitch_y,
                  body_h + key_h / 2 - 0.0005);
      keys.push_back(box_at({0.6 * pitch_x, 0.65 * pitch_y, key_h}, at));
    }
  }
  parts.push_back({"keys", merged(keys), PartSurface::dark});
  return parts;
}

// A folded wallet: the leather body rounded at its corners, the fold as a half-round back edge,
// a flap over the front half and a snap button.
Parts wallet(const ShapeBuilder& b) {
  const double l = b.x(), w = b.y(), h = b.z();
  const double flap = std::clamp(b.param("flap"), 0.0, 0.7) * l;
  const double body_h = flap > 0 ? 0.8 * h : h;
  // The fold: a half-round back edge (a half disc in x-z, extruded along y) behind the body.
  std::vector<V2> fold;
  for (int k = 0; k <= 8; ++k) {
    const double a = kShapePi / 2 + kShapePi * k / 8;
    fold.emplace_back(-l / 2 + body_h / 2 + body_h / 2 * std::cos(a),
                      body_h / 2 - body_h / 2 * std::sin(a));
  }
  std::reverse(fold.begin(), fold.end());
  Mesh body = slab_xy(rounded_rect(l - body_h / 2, w, b.param("corner") * w, 6), body_h, 0);
  body.translate({body_h / 4, 0, 0});
  Parts parts{{"body", body, PartSurface::textured},
              {"fold", extrude(fold, 0.98 * w), PartSurface::textured}};
  if (flap > 0) {
    parts.push_back({"flap",
                     slab_xy(rounded_rect(flap, 0.96 * w, 0.1 * w, 5), 0.12 * h, body_h - 0.001),
                     PartSurface::detail});
    parts.back().mesh.translate({l / 2 - flap / 2 - 0.002, 0, 0});
    parts.push_back(
        {"snap",
         cylinder_at(0.07 * w, 0.1 * h, V3::UnitZ(), {l / 2 - 0.2 * flap, 0, h - 0.05 * h}, 16),
         PartSurface::metal});
  }
  return parts;
}

}  // namespace

std::vector<ShapeEntry> desk_product_shapes() {
  return {
      {"cellphone", {{"corner", 0.12}, {"bezel", 0.05}}, cellphone},
      {"mouse", {{"button_length", 0.4}, {"wheel_radius", 0.2}}, mouse},
      {"pencilcase", {{"roundness", 0.4}, {"pull_at", 0.8}}, pencilcase},
      {"ringbinder", {{"cover", 0.003}, {"rings", 2}, {"label_width", 0.8}}, ringbinder},
      {"remote", {{"button_rows", 4}, {"button_columns", 3}, {"corner", 0.3}}, remote},
      {"wallet", {{"flap", 0.4}, {"corner", 0.12}}, wallet},
  };
}

}  // namespace icub::sim
