// The `lab:` section of a scene file (sim/lab/lab_spec.hpp), read strictly: a key that does not
// apply to the prop's kind (a `wall` on a desk) is refused like an unknown one.
#include "lab/lab_reader.hpp"

#include <filesystem>
#include <set>

#include "common/error.hpp"

namespace icub::sim::detail {
namespace {

using namespace yaml;

const NumberRange kCoordinate{-50.0, 50.0};

// The keys of each placement, besides kind, name, size and seed.
const std::set<std::string>& placement_keys(LabPlacement placement) {
  static const std::set<std::string> floor{"position", "yaw", "on", "screen", "objects"};
  static const std::set<std::string> wall{
      "wall", "at", "height", "intensity", "light_direction", "light_colour", "photo"};
  static const std::set<std::string> ceiling{"position", "on", "intensity", "light_colour"};
  switch (placement) {
    case LabPlacement::wall:
      return wall;
    case LabPlacement::ceiling:
      return ceiling;
    default:
      return floor;
  }
}

template <typename Names>
auto parse_name(const Names& names, const YAML::Node& node, const std::string& field,
                const YamlContext& context) {
  const std::string text = as_string(node, field, context);
  try {
    return names.parse(text);
  } catch (const Error& e) {
    context.fail(node, field, e.message());
  }
}

Eigen::Vector3d as_vector3(const YAML::Node& node, const std::string& field,
                           const YamlContext& context, const NumberRange& range) {
  const auto v = as_numbers(node, field, context, {3}, range);
  return {v[0], v[1], v[2]};
}

LabProp read_prop(const YAML::Node& node, const std::string& field, const YamlContext& context,
                  std::size_t index) {
  MapReader map(node, field, context);
  LabProp prop;
  const YAML::Node kind = map.take("kind");
  if (!kind) context.fail(node, map.field("kind"), "missing (" + kLabPropKindNames.list() + ")");
  prop.kind = parse_name(kLabPropKindNames, kind, map.field("kind"), context);
  prop.name = kLabPropKindNames.print(prop.kind) + "_" + std::to_string(index);
  const LabPlacement placement = placement_of(prop.kind);
  // Keys of another placement are refused before they are read.
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    static const std::set<std::string> common{"kind", "name", "size", "seed"};
    bool known_elsewhere = false;
    for (LabPlacement other : {LabPlacement::floor, LabPlacement::wall, LabPlacement::ceiling})
      known_elsewhere = known_elsewhere || placement_keys(other).contains(key);
    if (!common.contains(key) && known_elsewhere && !placement_keys(placement).contains(key))
      context.fail(entry.first, map.field(key),
                   "not a key of a " + kLabPropKindNames.print(prop.kind));
  }
  if (auto n = map.take("name"); n) prop.name = as_string(n, map.field("name"), context);
  if (auto n = map.take("size"); n)
    prop.size = as_numbers(n, map.field("size"), context,
                           {placement == LabPlacement::floor ? 3u : 2u}, {0.0, 20.0, Bound::open});
  if (auto n = map.take("seed"); n) prop.seed = as_seed(n, map.field("seed"), context);
  if (auto n = map.take("position"); n) {
    const auto v = as_numbers(n, map.field("position"), context,
                              placement == LabPlacement::floor ? std::initializer_list<size_t>{2, 3}
                                                               : std::initializer_list<size_t>{2},
                              kCoordinate);
    prop.position = {v[0], v[1]};
    if (v.size() == 3) prop.elevation = v[2];
  }
  if (auto n = map.take("yaw"); n) prop.yaw = as_number(n, map.field("yaw"), context, {-7.0, 7.0});
  if (auto n = map.take("on"); n) prop.on = as_bool(n, map.field("on"), context);
  if (auto n = map.take("screen"); n) {
    if (prop.kind != LabPropKind::monitor)
      context.fail(n, map.field("screen"), "only monitors have a screen");
    prop.screen = parse_name(kLabScreenNames, n, map.field("screen"), context);
  }
  if (auto n = map.take("objects"); n) prop.objects = as_strings(n, map.field("objects"), context);
  if (auto n = map.take("wall"); n)
    prop.wall = parse_name(kLabWallNames, n, map.field("wall"), context);
  if (auto n = map.take("at"); n) prop.at = as_number(n, map.field("at"), context, kCoordinate);
  if (auto n = map.take("height"); n)
    prop.height = as_number(n, map.field("height"), context, {0.0, 50.0});
  if (auto n = map.take("intensity"); n)
    prop.intensity = as_number(n, map.field("intensity"), context, {0.0, 1.0});
  if (auto n = map.take("light_direction"); n) {
    if (prop.kind != LabPropKind::window)
      context.fail(n, map.field("light_direction"), "only windows let daylight in");
    prop.light_direction = as_vector3(n, map.field("light_direction"), context, kCoordinate);
  }
  if (auto n = map.take("light_colour"); n)
    prop.light_colour = as_vector3(n, map.field("light_colour"), context, {0.0, 1.0});
  if (auto n = map.take("photo"); n) {
    if (prop.kind != LabPropKind::poster)
      context.fail(n, map.field("photo"), "only posters show photos");
    prop.photo = as_int(n, map.field("photo"), context, -1, 1000000);
  }
  map.finish();
  return prop;
}

}  // namespace

void read_lab(const YAML::Node& node, const YamlContext& context, const RoomSpec& room,
              LabSpec& lab) {
  MapReader map(node, "lab", context);
  if (auto n = map.take("photos"); n) {
    lab.photos = as_string(n, map.field("photos"), context);
    if (lab.photos.empty()) context.fail(n, map.field("photos"), "must not be empty");
    // Relative paths are relative to the scene file.
    if (std::filesystem::path(lab.photos).is_relative() && !context.file.empty())
      lab.photos = (std::filesystem::path(context.file).parent_path() / lab.photos)
                       .lexically_normal()
                       .string();
  }
  if (auto n = map.take("props"); n) {
    if (!n.IsSequence()) context.fail(n, map.field("props"), "expected a list of props");
    if (n.size() > kMaxLabProps)
      context.fail(
          n, map.field("props"),
          "at most " + std::to_string(kMaxLabProps) + " props, got " + std::to_string(n.size()));
    std::set<std::string> names;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string field = map.field("props") + "[" + std::to_string(i) + "]";
      LabProp prop = read_prop(n[i], field, context, i);
      try {
        check_lab_prop(prop, room, field);
      } catch (Error& e) {
        e.file(context.file);
        if (!n[i].Mark().is_null()) e.line(n[i].Mark().line + 1);
        throw;
      }
      if (!names.insert(prop.name).second)
        context.fail(n[i], field + ".name", "prop name '" + prop.name + "' is used twice");
      lab.props.push_back(std::move(prop));
    }
  }
  map.finish();
}

}  // namespace icub::sim::detail
