#include "sim/model/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "common/error.hpp"
#include "model/scene_robot.hpp"
#include "model/scene_surfaces.hpp"
#include "sim/lab/lab_fragment.hpp"
#include "sim/model/person_fragment.hpp"
#include "sim/model/robot_fragment.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/objects/object_fragment.hpp"

namespace icub::sim {
namespace {

using detail::mjcf_numbers;

// Uniform numbers from a seeded mt19937, the same on every standard library (unlike
// std::uniform_real_distribution), so a seed means the same scene everywhere.
class SeededUniform {
 public:
  explicit SeededUniform(unsigned seed) : engine_(seed) {}
  double operator()(double low, double high) {
    const double unit = static_cast<double>(engine_() >> 8) / 16777216.0;  // [0, 1)
    return low + (high - low) * unit;
  }
  size_t index(size_t count) { return static_cast<size_t>((*this)(0.0, 1.0) * count) % count; }

 private:
  std::mt19937 engine_;
};

Eigen::Quaterniond yaw_rotation(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

void jitter_colour(Eigen::Vector3d& colour, double amplitude, SeededUniform& uniform) {
  for (int c = 0; c < 3; ++c)
    colour[c] = std::clamp(colour[c] + uniform(-amplitude, amplitude), 0.0, 1.0);
}

// The spec after the seeded variation of lights, colours and object poses.
SceneSpec apply_variation(const SceneSpec& spec) {
  SceneSpec varied = spec;
  const VariationSpec& v = spec.variation;
  SeededUniform uniform(v.seed * 2654435761u + 0x9e37u);
  for (LightSpec& light : varied.lights) {
    light.intensity = std::clamp(
        light.intensity * (1.0 + uniform(-v.light_intensity, v.light_intensity)), 0.0, 1.0);
  }
  jitter_colour(varied.table.surface.colour, v.colour, uniform);
  jitter_colour(varied.room.floor.colour, v.colour, uniform);
  jitter_colour(varied.room.walls.colour, v.colour, uniform);
  for (SceneObjectSpec& object : varied.objects) {
    object.position.x() += uniform(-v.object_position, v.object_position);
    object.position.y() += uniform(-v.object_position, v.object_position);
    object.orientation = yaw_rotation(uniform(-v.object_yaw, v.object_yaw)) * object.orientation;
  }
  return varied;
}

double footprint_radius(const ObjectSpec& object) {
  return 0.5 * std::hypot(object.size.x(), object.size.y());
}

// Clutter: random catalogue objects at random free spots of the table top.
std::vector<SceneObjectSpec> place_clutter(const SceneSpec& spec,
                                           const ObjectCatalogue& catalogue) {
  const ClutterSpec& clutter = spec.clutter;
  std::vector<SceneObjectSpec> placed;
  if (clutter.count == 0) return placed;
  if (!spec.table.enabled) throw Error("clutter needs a table").field("clutter.count");
  std::vector<const ObjectSpec*> pool;
  for (const ObjectSpec& object : catalogue.objects()) {
    // Without named categories clutter is the lab's own things (the scenery set): the objects
    // of the recognition sets, and what they look like, stay out of the backgrounds.
    if (clutter.categories.empty() ? object.set == kScenerySet
                                   : std::find(clutter.categories.begin(), clutter.categories.end(),
                                               object.category) != clutter.categories.end()) {
      pool.push_back(&object);
    }
  }
  if (pool.empty())
    throw Error("no catalogue object in these categories").field("clutter.categories");
  // Footprints already taken on the table: the explicit objects.
  std::vector<std::pair<Eigen::Vector2d, double>> taken;
  for (const SceneObjectSpec& object : spec.objects) {
    taken.emplace_back(object.position.head<2>(),
                       footprint_radius(catalogue.get(object.catalogue_name)));
  }
  SeededUniform uniform(clutter.seed * 2246822519u + 0x51u);
  const Eigen::Vector2d half = spec.table.size / 2.0 - Eigen::Vector2d::Constant(clutter.margin);
  for (int k = 0; k < clutter.count; ++k) {
    bool found = false;
    // An object too big for the free space is swapped for another pick (the first pick's 500
    // attempts are as before, so scenes that built before build the same).
    for (int pick = 0; pick < 20 && !found; ++pick) {
      const ObjectSpec& choice = *pool[uniform.index(pool.size())];
      const double radius = footprint_radius(choice);
      for (int attempt = 0; attempt < 500 && !found; ++attempt) {
        const Eigen::Vector2d xy =
            spec.table.position + Eigen::Vector2d(uniform(-half.x() + radius, half.x() - radius),
                                                  uniform(-half.y() + radius, half.y() - radius));
        found = std::all_of(taken.begin(), taken.end(), [&](const auto& other) {
          return (other.first - xy).norm() > other.second + radius + 0.01;
        });
        if (found) {
          SceneObjectSpec object;
          object.name = "clutter_" + std::to_string(k);
          object.catalogue_name = choice.name;
          object.position = {xy.x(), xy.y(), 0.0};
          object.on_table = true;
          object.orientation = yaw_rotation(uniform(-M_PI, M_PI));
          placed.push_back(object);
          taken.emplace_back(xy, radius);
        }
      }
    }
    if (!found) {
      throw Error("cannot fit " + std::to_string(clutter.count) + " clutter objects on the table")
          .field("clutter.count");
    }
  }
  return placed;
}

std::string header_text(const SceneSpec& spec, const SceneBuildOptions& options) {
  const bool quality = options.quality == RenderQuality::quality;
  const int width = options.offscreen_width > 0
                        ? options.offscreen_width
                        : std::max(spec.robot.camera_width, options.minimum_offscreen_width);
  const int height = options.offscreen_height > 0
                         ? options.offscreen_height
                         : std::max(spec.robot.camera_height, options.minimum_offscreen_height);
  std::ostringstream header;
  // exactmeshinertia: MuJoCo 2.2's default mesh inertia underestimates the catalogue's hollow
  // shapes (docs/tuning.md#mesh-inertia); impratio 10 keeps squeezed objects in the robot's
  // fingers (sim/model/robot_fragment.hpp, kRobotGraspOptions). Speed mode's numslices and
  // numstacks, half MuJoCo's, draw spheres, capsules, ellipsoids and cylinders with a quarter of
  // the triangles (docs/tuning.md#primitive-tessellation).
  header << "<compiler angle=\"radian\" autolimits=\"true\" exactmeshinertia=\"true\"/>\n"
         << (spec.robot.enabled ? robot_compiler_settings() + "\n" : std::string())
         << "<option timestep=\"" << spec.timestep << "\" "
         << (spec.robot.enabled ? kRobotGraspOptions : "") << "/>\n"
         << "<size njmax=\"2000\" nconmax=\"500\"/>\n"
         << "<visual>\n"
         << "  <global offwidth=\"" << width << "\" offheight=\"" << height << "\"/>\n"
         << "  <quality shadowsize=\"" << (quality ? 4096 : 0) << "\" offsamples=\""
         << (quality ? 4 : 0) << "\" numslices=\"" << (quality ? 28 : 14) << "\" numstacks=\""
         << (quality ? 16 : 8) << "\"/>\n"
         << "  <map znear=\"0.005\" zfar=\"30\"/>\n"
         << "  <headlight ambient=\"0.25 0.25 0.25\" diffuse=\"0.3 0.3 0.3\" "
            "specular=\"0.05 0.05 0.05\"/>\n"
         << "</visual>\n";
  return header.str();
}

}  // namespace

void SceneBuildOptions::check() const {
  auto require = [](bool ok, const char* field, const char* message) {
    if (!ok) throw Error(message).field(std::string("SceneBuildOptions.") + field);
  };
  require(offscreen_width >= 0 && offscreen_width <= 8192, "offscreen_width",
          "must lie in [0, 8192]");
  require(offscreen_height >= 0 && offscreen_height <= 8192, "offscreen_height",
          "must lie in [0, 8192]");
  require(object_mesh_segments >= 8 && object_mesh_segments <= 256, "object_mesh_segments",
          "must lie in [8, 256]");
  require(minimum_offscreen_width >= 1 && minimum_offscreen_width <= 8192,
          "minimum_offscreen_width", "must lie in [1, 8192]");
  require(minimum_offscreen_height >= 1 && minimum_offscreen_height <= 8192,
          "minimum_offscreen_height", "must lie in [1, 8192]");
}

SceneIds scene_ids() {
  return {segmentation_id::background, segmentation_id::robot, segmentation_id::table,
          segmentation_id::room};
}

std::string BuiltScene::document() const {
  return compose_document(fragment, model_name, header);
}

BuiltScene build_scene(const SceneSpec& input, const SceneBuildOptions& options) {
  input.check();
  options.check();
  BuiltScene built;
  built.spec = apply_variation(input);
  const SceneSpec& spec = built.spec;
  built.model_name = spec.name;
  built.header = header_text(spec, options);
  built.room_id = segmentation_id::room;

  const unsigned texture_seed = spec.variation.seed;
  built.fragment.append(detail::room_fragment(spec.room, texture_seed));
  built.fragment.append(detail::lights_fragment(spec.lights));
  if (!spec.lab.props.empty()) {
    LabPart lab;
    try {
      lab = lab_fragment(spec.lab, spec.room, options.object_mesh_segments);
    } catch (Error& e) {
      if (!spec.source_file.empty() && !e.file()) e.file(spec.source_file);
      throw;
    }
    built.fragment.append(lab.fragment);
    built.labels.push_back({kLabBody, segmentation_id::room});
    for (const std::string& body : lab.object_bodies)
      built.labels.push_back({body, segmentation_id::room});
  }
  if (spec.table.enabled) {
    built.fragment.append(detail::table_fragment(spec.table, texture_seed));
    built.labels.push_back({"table", segmentation_id::table});
  }
  if (spec.robot.enabled) {
    detail::RobotPart robot = detail::robot_part(spec.robot);
    built.fragment.append(robot.fragment);
    built.robot_root_body = robot.root_body;
    built.labels.push_back({robot.root_body, segmentation_id::robot});
  }

  const ObjectCatalogue& catalogue = ObjectCatalogue::builtin();
  std::vector<SceneObjectSpec> objects = spec.objects;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (!catalogue.contains(objects[i].catalogue_name)) {
      try {
        catalogue.get(objects[i].catalogue_name);  // throws with the closest names
      } catch (Error& e) {
        e.field("objects[" + std::to_string(i) + "].catalogue");
        if (!spec.source_file.empty()) e.file(spec.source_file);
        throw;
      }
    }
  }
  const std::vector<SceneObjectSpec> clutter = place_clutter(spec, catalogue);
  const size_t explicit_count = objects.size();
  objects.insert(objects.end(), clutter.begin(), clutter.end());
  for (size_t i = 0; i < objects.size(); ++i) {
    const SceneObjectSpec& object = objects[i];
    const ObjectSpec& entry = catalogue.get(object.catalogue_name);
    ObjectPlacement placement;
    placement.body_name = "obj_" + object.name;
    placement.position = object.position;
    // Resting on the table: 1 mm above the top, so the first step starts without penetration.
    if (object.on_table) placement.position.z() = spec.table.height + 0.001;
    const Eigen::Quaterniond& q = object.orientation;
    placement.quaternion = {q.w(), q.x(), q.y(), q.z()};
    placement.free_joint = object.free;
    placement.variation_seed = spec.variation.object_look ? spec.variation.seed + 1 + i : 0;
    ObjectFragmentOptions object_options;
    object_options.segments = options.object_mesh_segments;
    built.fragment.append(object_fragment(entry, placement, object_options));
    // Clutter is scenery: it gets the room's id (sim/objects/object_catalogue.hpp).
    const int id = i < explicit_count ? entry.id : segmentation_id::room;
    built.labels.push_back({placement.body_name, id});
    built.objects.push_back(
        {object.name, object.catalogue_name, placement.body_name, id, object.free});
  }
  // Bystanders stand in their pose of time 0; sessions move them with update_people.
  if (!spec.people.empty()) add_people(built, spec.people);
  return built;
}

ModelPtr compile_scene(const BuiltScene& scene) {
  VirtualFiles files;
  const std::string main_file = scene.model_name + ".xml";
  files.add(main_file, scene.document());
  for (const auto& [name, bytes] : scene.fragment.files) files.add(name, bytes);
  return compile_model(files, main_file);
}

}  // namespace icub::sim
