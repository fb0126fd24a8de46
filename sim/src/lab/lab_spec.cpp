// LabSpec checks and defaults (sim/lab/lab_spec.hpp).
#include "sim/lab/lab_spec.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/error.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::sim {
namespace {

// An object held before the eyes stays nearer than any furniture (the depth cue).
constexpr double kRobotClearance = 1.0;  // m

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw Error(message).field(field);
}

bool valid_name(const std::string& name) {
  return !name.empty() && name.size() <= 64 &&
         name.find_first_not_of(
             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") ==
             std::string::npos;
}

// Distance from the robot (the origin) to the prop's footprint, a rotated rectangle.
double footprint_distance(const LabProp& prop, double depth, double width) {
  const double yaw = prop.yaw.value_or(std::atan2(-prop.position.y(), -prop.position.x()));
  const Eigen::Vector2d d = -prop.position;  // origin relative to the prop centre
  const double local_x = std::cos(yaw) * d.x() + std::sin(yaw) * d.y();
  const double local_y = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
  const double dx = std::max(0.0, std::abs(local_x) - depth / 2.0);
  const double dy = std::max(0.0, std::abs(local_y) - width / 2.0);
  return std::hypot(dx, dy);
}

}  // namespace

LabPlacement placement_of(LabPropKind kind) {
  switch (kind) {
    case LabPropKind::poster:
    case LabPropKind::window:
    case LabPropKind::door:
    case LabPropKind::whiteboard:
      return LabPlacement::wall;
    case LabPropKind::ceiling_light:
      return LabPlacement::ceiling;
    default:
      return LabPlacement::floor;
  }
}

std::vector<double> default_lab_size(LabPropKind kind) {
  switch (kind) {
    case LabPropKind::desk:
      return {0.7, 1.4, 0.74};
    case LabPropKind::monitor:
      return {0.2, 0.55, 0.36};
    case LabPropKind::chair:
      return {0.5, 0.5, 0.9};
    case LabPropKind::shelf:
      return {0.35, 1.0, 1.8};
    case LabPropKind::cabinet:
      return {0.5, 0.8, 1.0};
    case LabPropKind::poster:
      return {0.6, 0.85};
    case LabPropKind::window:
      return {1.4, 1.1};
    case LabPropKind::door:
      return {0.9, 2.05};
    case LabPropKind::whiteboard:
      return {1.8, 1.1};
    case LabPropKind::ceiling_light:
      return {1.2, 0.3};
  }
  return {1.0, 1.0, 1.0};
}

std::vector<double> lab_size(const LabProp& prop) {
  return prop.size.empty() ? default_lab_size(prop.kind) : prop.size;
}

void check_lab_prop(const LabProp& prop, const RoomSpec& room, const std::string& field) {
  const LabPlacement placement = placement_of(prop.kind);
  const std::vector<double> size = lab_size(prop);
  require(prop.name != "ceiling", field + ".name", "'ceiling' is the lab's own (the ceiling)");
  const std::size_t expected = placement == LabPlacement::floor ? 3 : 2;
  require(valid_name(prop.name), field + ".name",
          "must be 1-64 letters, digits, '_' or '-', got '" + prop.name + "'");
  require(size.size() == expected, field + ".size",
          "a " + kLabPropKindNames.print(prop.kind) + " takes " + std::to_string(expected) +
              " numbers");
  for (double s : size)
    require(s > 0.0 && s <= 2.0 * room.half_extent, field + ".size",
            "must be positive and fit in the room");
  const double e = room.half_extent;
  if (placement == LabPlacement::floor) {
    const double reach = 0.5 * std::hypot(size[0], size[1]);
    require(std::abs(prop.position.x()) + reach <= e && std::abs(prop.position.y()) + reach <= e,
            field + ".position",
            "the prop must stand inside the room (walls at ±" + std::to_string(e) + " m)");
    require(footprint_distance(prop, size[0], size[1]) >= kRobotClearance, field + ".position",
            "floor props keep 1 m clear of the robot (the shown object must stay the nearest)");
    const double elevation = prop.elevation.value_or(0.0);
    require(elevation >= 0.0 && elevation + size[2] <= room.wall_height, field + ".position",
            "the prop must stand between the floor and the ceiling");
  } else if (placement == LabPlacement::wall) {
    require(std::abs(prop.at) + size[0] / 2.0 <= e, field + ".at",
            "the prop must lie on the wall (|at| + width/2 <= " + std::to_string(e) + " m)");
    const double centre = prop.height.value_or(size[1] / 2.0);
    require(centre - size[1] / 2.0 >= -1e-9 && centre + size[1] / 2.0 <= room.wall_height,
            field + ".height", "the prop must lie between the floor and the ceiling");
  } else {
    require(std::abs(prop.position.x()) + size[0] / 2.0 <= e &&
                std::abs(prop.position.y()) + size[1] / 2.0 <= e,
            field + ".position", "the light must hang inside the room");
  }
  require(prop.intensity <= 1.0, field + ".intensity", "must lie in [0, 1]");
  require(prop.light_colour.minCoeff() >= 0.0 && prop.light_colour.maxCoeff() <= 1.0,
          field + ".light_colour", "colour channels must lie in [0, 1]");
  require(!prop.light_direction || prop.light_direction->norm() > 1e-9, field + ".light_direction",
          "must not be zero");
  require(prop.objects.size() <= kMaxShelfObjects, field + ".objects",
          "at most " + std::to_string(kMaxShelfObjects) + " objects on a shelf");
  require(prop.objects.empty() || prop.kind == LabPropKind::shelf, field + ".objects",
          "only shelves hold objects");
  require(prop.photo >= -1, field + ".photo", "must be -1 (the poster's turn) or a photo index");
}

void check_lab(const LabSpec& lab, const RoomSpec& room, const std::string& field) {
  require(lab.props.size() <= kMaxLabProps, field + ".props",
          "at most " + std::to_string(kMaxLabProps) + " props");
  std::set<std::string> names;
  for (std::size_t i = 0; i < lab.props.size(); ++i) {
    const std::string item = field + ".props[" + std::to_string(i) + "]";
    check_lab_prop(lab.props[i], room, item);
    require(names.insert(lab.props[i].name).second, item + ".name",
            "prop name '" + lab.props[i].name + "' is used twice");
  }
}

std::size_t lab_light_count(const LabSpec& lab) {
  std::size_t count = 0;
  for (const LabProp& prop : lab.props) {
    const bool window = prop.kind == LabPropKind::window;
    const bool lamp = prop.kind == LabPropKind::ceiling_light && prop.on;
    if ((window || lamp) && prop.intensity != 0.0) ++count;
  }
  return count;
}

}  // namespace icub::sim
