#include "sim/model/scene_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/strict_yaml.hpp"
#include "lab/lab_reader.hpp"
#include "model/scene_people.hpp"

namespace icub::sim {
namespace {

// The strict reader (common/strict_yaml.hpp); Context names the file in every error.
using namespace yaml;
using Context = YamlContext;

// The twin's world fits in a cube of this half-size (metres); anything beyond is a typo.
constexpr double kWorldHalfSize = 50.0;
const NumberRange kCoordinate{-kWorldHalfSize, kWorldHalfSize};
const NumberRange kUnitInterval{0.0, 1.0};
const NumberRange kPositiveLength{0.0, kWorldHalfSize, Bound::open};

Eigen::Vector3d as_vector3(const YAML::Node& node, const std::string& field, const Context& context,
                           const NumberRange& range = kCoordinate) {
  const auto v = as_numbers(node, field, context, {3}, range);
  return {v[0], v[1], v[2]};
}

Eigen::Vector2d as_vector2(const YAML::Node& node, const std::string& field, const Context& context,
                           const NumberRange& range = kCoordinate) {
  const auto v = as_numbers(node, field, context, {2}, range);
  return {v[0], v[1]};
}

void read_surface(const YAML::Node& node, const std::string& field, const Context& context,
                  SurfaceSpec& surface) {
  MapReader map(node, field, context);
  if (auto n = map.take("colour"); n)
    surface.colour = as_vector3(n, map.field("colour"), context, kUnitInterval);
  if (auto n = map.take("texture"); n)
    surface.texture = as_string(n, map.field("texture"), context);
  if (auto n = map.take("texture_scale"); n) {
    surface.texture_scale =
        as_number(n, map.field("texture_scale"), context, {0.0, 1000.0, Bound::open});
  }
  map.finish();
}

void read_table(const YAML::Node& node, const Context& context, TableSpec& table) {
  MapReader map(node, "table", context);
  if (auto n = map.take("enabled"); n) table.enabled = as_bool(n, map.field("enabled"), context);
  if (auto n = map.take("position"); n)
    table.position = as_vector2(n, map.field("position"), context);
  if (auto n = map.take("size"); n)
    table.size = as_vector2(n, map.field("size"), context, kPositiveLength);
  if (auto n = map.take("height"); n)
    table.height = as_number(n, map.field("height"), context, {0.0, 3.0, Bound::open, Bound::open});
  if (auto n = map.take("thickness"); n) {
    table.thickness =
        as_number(n, map.field("thickness"), context, {0.0, 3.0, Bound::open, Bound::open});
  }
  if (auto n = map.take("surface"); n)
    read_surface(n, map.field("surface"), context, table.surface);
  map.finish();
}

void read_room(const YAML::Node& node, const Context& context, RoomSpec& room) {
  MapReader map(node, "room", context);
  if (auto n = map.take("floor"); n) read_surface(n, map.field("floor"), context, room.floor);
  if (auto n = map.take("walls"); n) read_surface(n, map.field("walls"), context, room.walls);
  if (auto n = map.take("half_extent"); n) {
    room.half_extent =
        as_number(n, map.field("half_extent"), context, {0.5, kWorldHalfSize, Bound::open});
  }
  if (auto n = map.take("wall_height"); n) {
    room.wall_height = as_number(n, map.field("wall_height"), context, kPositiveLength);
  }
  map.finish();
}

LightSpec read_light(const YAML::Node& node, const std::string& field, const Context& context) {
  LightSpec light;
  MapReader map(node, field, context);
  if (auto n = map.take("position"); n)
    light.position = as_vector3(n, map.field("position"), context);
  if (auto n = map.take("direction"); n) {
    light.direction = as_vector3(n, map.field("direction"), context);
    if (light.direction.norm() < 1e-9) context.fail(n, map.field("direction"), "must not be zero");
  }
  if (auto n = map.take("intensity"); n) {
    light.intensity = as_number(n, map.field("intensity"), context, kUnitInterval);
  }
  if (auto n = map.take("colour"); n)
    light.colour = as_vector3(n, map.field("colour"), context, kUnitInterval);
  if (auto n = map.take("cast_shadow"); n) {
    light.cast_shadow = as_bool(n, map.field("cast_shadow"), context);
  }
  map.finish();
  return light;
}

SceneObjectSpec read_object(const YAML::Node& node, const std::string& field,
                            const Context& context) {
  SceneObjectSpec object;
  MapReader map(node, field, context);
  const auto catalogue = map.take("catalogue");
  if (!catalogue) context.fail(node, map.field("catalogue"), "missing (the catalogue object name)");
  object.catalogue_name = as_string(catalogue, map.field("catalogue"), context);
  object.name = object.catalogue_name;
  if (auto n = map.take("name"); n) object.name = as_string(n, map.field("name"), context);
  if (auto n = map.take("pose"); n) {
    const auto v = as_numbers(n, map.field("pose"), context, {2, 3, 7});
    for (std::size_t i = 0; i < std::min<std::size_t>(v.size(), 3); ++i)
      if (!kCoordinate.contains(v[i]))
        context.fail(n[i], map.field("pose") + "[" + std::to_string(i) + "]",
                     "must lie in " + kCoordinate.text() + ", got " + n[i].Scalar());
    object.on_table = v.size() == 2;
    object.position = {v[0], v[1], v.size() == 2 ? 0.0 : v[2]};
    if (v.size() == 7) {
      const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);  // w x y z, as MuJoCo
      if (q.norm() < 1e-9) context.fail(n, map.field("pose"), "the quaternion must not be zero");
      object.orientation = q.normalized();
    }
  }
  if (auto n = map.take("free"); n) object.free = as_bool(n, map.field("free"), context);
  map.finish();
  return object;
}

void read_clutter(const YAML::Node& node, const Context& context, ClutterSpec& clutter) {
  MapReader map(node, "clutter", context);
  if (auto n = map.take("count"); n) clutter.count = as_int(n, map.field("count"), context, 0, 50);
  if (auto n = map.take("seed"); n) {
    clutter.seed = as_seed(n, map.field("seed"), context);
  }
  if (auto n = map.take("categories"); n) {
    if (!n.IsSequence()) context.fail(n, map.field("categories"), "expected a list of names");
    for (size_t i = 0; i < n.size(); ++i) {
      clutter.categories.push_back(
          as_string(n[i], map.field("categories") + "[" + std::to_string(i) + "]", context));
    }
  }
  if (auto n = map.take("margin"); n)
    clutter.margin = as_number(n, map.field("margin"), context, {0.0, 10.0});
  map.finish();
}

void read_robot(const YAML::Node& node, const Context& context, RobotSpec& robot) {
  MapReader map(node, "robot", context);
  if (auto n = map.take("enabled"); n) robot.enabled = as_bool(n, map.field("enabled"), context);
  if (auto n = map.take("urdf"); n) {
    robot.urdf_path = as_string(n, map.field("urdf"), context);
    // Relative paths are relative to the scene file.
    if (!robot.urdf_path.empty() && std::filesystem::path(robot.urdf_path).is_relative() &&
        !context.file.empty()) {
      robot.urdf_path = (std::filesystem::path(context.file).parent_path() / robot.urdf_path)
                            .lexically_normal()
                            .string();
    }
  }
  if (auto n = map.take("camera"); n) {
    MapReader camera(n, map.field("camera"), context);
    if (auto w = camera.take("width"); w)
      robot.camera_width = as_int(w, camera.field("width"), context, 16, 4096);
    if (auto h = camera.take("height"); h) {
      robot.camera_height = as_int(h, camera.field("height"), context, 16, 4096);
    }
    if (auto f = camera.take("fx"); f)
      robot.camera_fx = as_number(f, camera.field("fx"), context, {0.0, 1e5, Bound::open});
    camera.finish();
  }
  if (auto n = map.take("joints"); n) {
    MapReader joints(n, map.field("joints"), context);
    for (const auto& entry : n) {
      const auto name = entry.first.as<std::string>();
      robot.initial_joints.emplace_back(
          name, as_number(joints.take(name), joints.field(name), context, {-7.0, 7.0}));  // rad
    }
    joints.finish();
  }
  if (auto n = map.take("look_at"); n) robot.look_at = as_vector3(n, map.field("look_at"), context);
  map.finish();
}

void read_variation(const YAML::Node& node, const Context& context, VariationSpec& variation) {
  MapReader map(node, "variation", context);
  if (auto n = map.take("seed"); n) {
    variation.seed = as_seed(n, map.field("seed"), context);
  }
  if (auto n = map.take("light_intensity"); n) {
    variation.light_intensity =
        as_number(n, map.field("light_intensity"), context, {0.0, 1.0, Bound::closed, Bound::open});
  }
  if (auto n = map.take("colour"); n)
    variation.colour = as_number(n, map.field("colour"), context, {0.0, 0.5});
  if (auto n = map.take("object_position"); n) {
    variation.object_position = as_number(n, map.field("object_position"), context, {0.0, 1.0});
  }
  if (auto n = map.take("object_yaw"); n) {
    variation.object_yaw = as_number(n, map.field("object_yaw"), context, {0.0, 7.0});
  }
  if (auto n = map.take("object_look"); n) {
    variation.object_look = as_bool(n, map.field("object_look"), context);
  }
  map.finish();
}

SceneSpec read_scene(const YAML::Node& root, const Context& context) {
  SceneSpec spec;
  spec.source_file = context.file;
  spec.name = std::filesystem::path(context.file).stem().string();
  if (spec.name.empty()) spec.name = "scene";
  MapReader map(root, "", context);
  if (auto n = map.take("name"); n) spec.name = as_string(n, "name", context);
  if (auto n = map.take("timestep"); n)
    spec.timestep = as_number(n, "timestep", context, {kMinTimestep, 0.05});
  if (auto n = map.take("table"); n) read_table(n, context, spec.table);
  if (auto n = map.take("room"); n) read_room(n, context, spec.room);
  if (auto n = map.take("lights"); n) {
    if (!n.IsSequence()) context.fail(n, "lights", "expected a list of lights");
    spec.lights.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      spec.lights.push_back(read_light(n[i], "lights[" + std::to_string(i) + "]", context));
    }
  }
  if (auto n = map.take("objects"); n) {
    if (!n.IsSequence()) context.fail(n, "objects", "expected a list of objects");
    if (n.size() > kMaxSceneObjects)
      context.fail(n, "objects",
                   "at most " + std::to_string(kMaxSceneObjects) + " objects, got " +
                       std::to_string(n.size()));
    for (size_t i = 0; i < n.size(); ++i) {
      spec.objects.push_back(read_object(n[i], "objects[" + std::to_string(i) + "]", context));
    }
  }
  if (auto n = map.take("clutter"); n) read_clutter(n, context, spec.clutter);
  if (auto n = map.take("lab"); n) detail::read_lab(n, context, spec.room, spec.lab);
  if (auto n = map.take("people"); n) detail::read_people(n, context, spec.room, spec.people);
  if (auto n = map.take("robot"); n) read_robot(n, context, spec.robot);
  if (auto n = map.take("variation"); n) read_variation(n, context, spec.variation);
  map.finish();
  return spec;
}

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw Error(message).field(field);
}

void check_colour(const Eigen::Vector3d& colour, const std::string& field) {
  require(colour.minCoeff() >= 0.0 && colour.maxCoeff() <= 1.0, field,
          "colour channels must lie in [0, 1]");
}

void check_surface(const SurfaceSpec& surface, const std::string& field) {
  check_colour(surface.colour, field + ".colour");
  static const std::set<std::string> textures{"plain", "checker", "wood", "noise"};
  require(textures.contains(surface.texture), field + ".texture",
          "unknown texture '" + surface.texture + "' (plain, checker, wood or noise)");
  require(surface.texture_scale > 0.0, field + ".texture_scale", "must be positive");
}

}  // namespace

void SceneSpec::check() const {
  require(!name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTU"
                                                  "VWXYZ0123456789_-") == std::string::npos,
          "name", "scene name must be letters, digits, '_' or '-'");
  require(timestep >= kMinTimestep && timestep <= 0.05, "timestep", "must lie in [1e-05, 0.05] s");
  require(objects.size() <= kMaxSceneObjects, "objects",
          "at most " + std::to_string(kMaxSceneObjects) + " objects");
  require(table.size.minCoeff() > 0.0, "table.size", "must be positive");
  require(table.height > 0.0 && table.height < 3.0, "table.height", "must lie in (0, 3) m");
  require(table.thickness > 0.0 && table.thickness < table.height, "table.thickness",
          "must be positive and less than the height");
  check_surface(table.surface, "table.surface");
  check_surface(room.floor, "room.floor");
  check_surface(room.walls, "room.walls");
  require(room.half_extent > 0.5, "room.half_extent", "must exceed 0.5 m");
  require(room.wall_height > 0.0, "room.wall_height", "must be positive");
  for (size_t i = 0; i < lights.size(); ++i) {
    const std::string field = "lights[" + std::to_string(i) + "]";
    require(lights[i].direction.norm() > 1e-9, field + ".direction", "must not be zero");
    require(lights[i].intensity >= 0.0 && lights[i].intensity <= 1.0, field + ".intensity",
            "must lie in [0, 1]");
    check_colour(lights[i].colour, field + ".colour");
  }
  std::set<std::string> names;
  for (size_t i = 0; i < objects.size(); ++i) {
    const std::string field = "objects[" + std::to_string(i) + "]";
    require(!objects[i].catalogue_name.empty(), field + ".catalogue", "must not be empty");
    require(!objects[i].name.empty(), field + ".name", "must not be empty");
    require(names.insert(objects[i].name).second, field + ".name",
            "object name '" + objects[i].name + "' is used twice");
    require(std::abs(objects[i].orientation.norm() - 1.0) < 1e-6, field + ".pose",
            "the orientation must be a unit quaternion");
    require(table.enabled || !objects[i].on_table, field + ".pose",
            "[x, y] stands the object on the table, but the scene has no table: give x, y, z");
  }
  check_lab(lab, room, "lab");
  require(lights.size() + lab_light_count(lab) <= kMaxSceneLights, "lights",
          "at most " + std::to_string(kMaxSceneLights) +
              " lights with the lab's windows and ceiling lights (the renderer draws 8 with "
              "the headlight, and a session may add one)");
  check_people(people, room);
  require(clutter.count >= 0 && clutter.count <= 50, "clutter.count", "must lie in [0, 50]");
  require(clutter.margin >= 0.0, "clutter.margin", "must not be negative");
  require(robot.camera_width >= 16 && robot.camera_width <= 4096, "robot.camera.width",
          "must lie in [16, 4096] pixels");
  require(robot.camera_height >= 16 && robot.camera_height <= 4096, "robot.camera.height",
          "must lie in [16, 4096] pixels");
  require(!robot.camera_fx || *robot.camera_fx > 0.0, "robot.camera.fx", "must be positive");
  require(variation.light_intensity >= 0.0 && variation.light_intensity < 1.0,
          "variation.light_intensity", "must lie in [0, 1)");
  require(variation.colour >= 0.0 && variation.colour <= 0.5, "variation.colour",
          "must lie in [0, 0.5]");
  require(variation.object_position >= 0.0, "variation.object_position", "must not be negative");
  require(variation.object_yaw >= 0.0, "variation.object_yaw", "must not be negative");
}

SceneSpec parse_scene_spec(const std::string& yaml_text, const std::string& source_name) {
  const Context context{source_name};
  const YAML::Node root = yaml::load_yaml(yaml_text, source_name);
  SceneSpec spec = read_scene(root, context);
  try {
    spec.check();
  } catch (Error& e) {
    e.file(source_name);
    throw;
  }
  return spec;
}

SceneSpec load_scene_spec(const std::string& path) {
  return parse_scene_spec(read_yaml_file(path, "scene file"), path);
}

std::string default_scene_path() {
  return ICUB_TWIN_MODELS_DIR "/scenes/tabletop.yaml";
}

std::string lab_scene_path() {
  return ICUB_TWIN_MODELS_DIR "/scenes/lab.yaml";
}

}  // namespace icub::sim
