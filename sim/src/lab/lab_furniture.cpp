// The floor props of the lab (lab_geometry.hpp): desks, monitors, chairs, cabinets, shelves.
#include <cmath>

#include "common/error.hpp"
#include "lab/lab_geometry.hpp"
#include "lab/lab_textures.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/objects/object_fragment.hpp"

namespace icub::sim::detail {
namespace {

using V = Eigen::Vector3d;

const V kMetal{0.55, 0.56, 0.58};
const V kDark{0.08, 0.08, 0.09};

V wood_or_laminate(LookRandom& random) {
  static const V tops[] = {
      {0.72, 0.58, 0.42}, {0.88, 0.88, 0.86}, {0.55, 0.42, 0.30}, {0.62, 0.63, 0.62}};
  return random.tint(tops[random.integer(0, 3)], 0.05);
}

}  // namespace

void write_desk(const LabProp& prop, PropWriter& w) {
  const auto s = lab_size(prop);
  const double d = s[0] / 2, half_w = s[1] / 2, h = s[2];
  LookRandom random(prop.seed);
  const V top = wood_or_laminate(random);
  const V frame = random.tint(random.uniform(0, 1) < 0.5 ? kMetal : V(0.25, 0.25, 0.27), 0.05);
  w.box({0, 0, h - 0.015}, {d, half_w, 0.015}, top);
  for (double side : {-1.0, 1.0})
    w.box({0, side * (half_w - 0.03), (h - 0.03) / 2}, {d - 0.03, 0.02, (h - 0.03) / 2}, frame);
  w.box({-d + 0.03, 0, h * 0.6}, {0.01, half_w - 0.05, h * 0.25}, frame);  // modesty panel
  if (random.uniform(0, 1) < 0.6)                                          // a keyboard
    w.box({d * 0.45, random.uniform(-0.2, 0.2) * half_w, h + 0.01}, {0.07, 0.22, 0.01},
          random.tint({0.15, 0.15, 0.16}, 0.05));
}

void write_monitor(const LabProp& prop, PropWriter& w) {
  const auto s = lab_size(prop);
  const double e = prop.elevation.value_or(0.74);
  const double half_w = s[1] / 2, sh = s[2];
  LookRandom random(prop.seed);
  const V casing = random.tint(random.uniform(0, 1) < 0.7 ? kDark : V(0.75, 0.75, 0.76), 0.03);
  const double bottom = e + 0.1;
  w.box({0, 0, e + 0.01}, {std::min(0.1, s[0] / 2), 0.12, 0.01}, casing);  // foot
  w.box({-0.03, 0, e + 0.06}, {0.015, 0.03, 0.05}, casing);                // neck
  w.box({-0.01, 0, bottom + sh / 2}, {0.02, half_w, sh / 2}, casing);      // case
  const LabScreen screen = prop.screen.value_or(static_cast<LabScreen>(prop.seed % 3));
  cv::Mat image = screen_texture(screen, prop.seed);
  if (!prop.on) image.setTo(cv::Scalar(18, 18, 20));
  w.panel({0.011, 0, bottom + sh / 2}, {0.004, 2 * half_w - 0.03, sh - 0.03}, image,
          prop.on ? 0.85 : 0.0);
}

void write_chair(const LabProp& prop, PropWriter& w) {
  const auto s = lab_size(prop);
  const double d = s[0] / 2, half_w = s[1] / 2, h = s[2];
  LookRandom random(prop.seed);
  static const V fabrics[] = {{0.10, 0.12, 0.30},
                              {0.08, 0.08, 0.08},
                              {0.45, 0.08, 0.08},
                              {0.35, 0.36, 0.38},
                              {0.10, 0.30, 0.20}};
  const V fabric = random.tint(fabrics[random.integer(0, 4)], 0.04);
  const double seat = std::min(0.46, 0.5 * h);
  w.box({0, 0, seat}, {d, half_w, 0.035}, fabric);
  w.box({-d + 0.03, 0, (seat + h) / 2 + 0.03}, {0.03, half_w - 0.03, (h - seat) / 2 - 0.03},
        fabric);
  w.cylinder({0, 0, seat / 2}, 0.025, seat / 2 - 0.03, kDark);
  w.box({0, 0, 0.035}, {d * 0.9, 0.03, 0.02}, kDark);  // a cross for the five-star base
  w.box({0, 0, 0.035}, {0.03, half_w * 0.9, 0.02}, kDark);
}

void write_cabinet(const LabProp& prop, PropWriter& w) {
  const auto s = lab_size(prop);
  const double d = s[0] / 2, half_w = s[1] / 2, h = s[2];
  LookRandom random(prop.seed);
  const V body =
      random.tint(random.uniform(0, 1) < 0.5 ? V(0.78, 0.78, 0.76) : V(0.45, 0.47, 0.5), 0.05);
  w.box({0, 0, h / 2}, {d, half_w, h / 2}, body);
  const int drawers = std::clamp(static_cast<int>(std::lround(h / 0.3)), 1, 5);
  const double pitch = h / drawers;
  for (int k = 0; k < drawers; ++k) {
    const double z = (k + 0.5) * pitch;
    w.box({d + 0.005, 0, z}, {0.005, half_w - 0.02, pitch / 2 - 0.015}, 0.92 * body);
    w.box({d + 0.02, 0, z + pitch * 0.25}, {0.01, 0.08, 0.008}, kMetal);
  }
}

void write_shelf(const LabProp& prop, PropWriter& w, const std::string& field,
                 int object_mesh_segments, std::vector<std::string>& shelf_objects) {
  const auto s = lab_size(prop);
  const double d = s[0] / 2, half_w = s[1] / 2, h = s[2];
  LookRandom random(prop.seed);
  const V frame = wood_or_laminate(random);
  for (double side : {-1.0, 1.0})
    w.box({0, side * (half_w - 0.01), h / 2}, {d, 0.01, h / 2}, frame);
  w.box({-d + 0.005, 0, h / 2}, {0.005, half_w, h / 2}, 0.85 * frame);  // back
  const int boards = std::clamp(static_cast<int>(std::lround(h / 0.4)), 2, 6);
  const double pitch = (h - 0.02) / boards;
  for (int k = 0; k <= boards; ++k)
    w.box({0, 0, 0.01 + k * pitch}, {d, half_w - 0.02, 0.01}, frame);
  // Catalogue objects, spread over the boards from the top down; without any, books and jars.
  const ObjectCatalogue& catalogue = ObjectCatalogue::builtin();
  for (std::size_t i = 0; i < prop.objects.size(); ++i) {
    const std::string item = field + ".objects[" + std::to_string(i) + "]";
    if (!catalogue.contains(prop.objects[i])) {
      try {
        catalogue.get(prop.objects[i]);  // throws with the closest names
      } catch (Error& e) {
        throw e.field(item);
      }
    }
    const ObjectSpec& object = catalogue.get(prop.objects[i]);
    const std::size_t per_board = 3;
    const int board = boards - 1 - static_cast<int>(i / per_board) % boards;
    const double slot = (static_cast<double>(i % per_board) + 0.5) / per_board;
    ObjectPlacement placement;
    placement.body_name = w.prefix() + "_obj_" + std::to_string(i);
    placement.position =
        w.world({0.0, -half_w + 0.03 + slot * (2 * half_w - 0.06), 0.02 + board * pitch + 0.001});
    placement.free_joint = false;
    const double yaw = std::atan2(w.world({1, 0, 0}).y() - w.world({0, 0, 0}).y(),
                                  w.world({1, 0, 0}).x() - w.world({0, 0, 0}).x()) +
                       random.uniform(-0.4, 0.4);
    placement.quaternion = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
    ObjectFragmentOptions options;
    options.segments = object_mesh_segments;
    options.texture_size = 128;
    MjcfFragment object_mjcf = object_fragment(object, placement, options);
    w.append(object_mjcf);
    shelf_objects.push_back(placement.body_name);
  }
  if (!prop.objects.empty()) return;
  for (int k = 0; k < boards; ++k) {
    double y = -half_w + 0.04;
    const double z = 0.02 + k * pitch;
    for (int item = 0; item < 5 && y < half_w - 0.1; ++item) {
      const V colour = random.tint(
          {random.uniform(0.1, 0.8), random.uniform(0.1, 0.7), random.uniform(0.1, 0.7)}, 0.05);
      if (random.uniform(0, 1) < 0.2) {  // a jar or a mug
        const double r = random.uniform(0.03, 0.05), hh = random.uniform(0.04, 0.09);
        w.cylinder({random.uniform(-0.05, 0.05), y + r, z + hh}, r, hh, colour);
        y += 2 * r + 0.03;
      } else {  // a run of books, one box
        const double width = random.uniform(0.08, 0.22);
        const double height = std::min(random.uniform(0.16, 0.3), pitch - 0.04);
        const double depth = std::min(random.uniform(0.15, 0.24), 2 * d - 0.04);
        w.box({-d + 0.02 + depth / 2, y + width / 2, z + height / 2},
              {depth / 2, width / 2, height / 2}, colour);
        y += width + random.uniform(0.0, 0.12);
      }
    }
  }
}

}  // namespace icub::sim::detail
