#include "sim/objects/object_fragment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "sim/objects/object_shapes.hpp"
#include "sim/objects/procedural_mesh.hpp"
#include "sim/objects/procedural_texture.hpp"
#include "sim/objects/user_objects.hpp"

namespace icub::sim {
namespace {

// splitmix64: decorrelates the seeds derived from one variation seed.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::string rgba(const Colour& c, double alpha = 1) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g %.4g %.4g %.4g", c.r, c.g, c.b, alpha);
  return text;
}

// The attributes of a <material> after its name and texture: rgba, specular, shininess and, when
// set, reflectance.
std::string material_attributes(const Colour& colour, const SurfaceMaterial& m) {
  char text[96];
  std::snprintf(text, sizeof text, "rgba=\"%s\" specular=\"%.4g\" shininess=\"%.4g\"",
                rgba(colour, m.alpha).c_str(), m.specular, m.shininess);
  std::string out = text;
  if (m.reflectance > 0) {
    std::snprintf(text, sizeof text, " reflectance=\"%.4g\"", m.reflectance);
    out += text;
  }
  return out;
}

// Shapes whose texture wraps around an axis get a 2:1 texture (u around, v along).
bool wraps(const std::string& shape) {
  static const std::set<std::string> wrapped{"bottle",     "can",     "mug",     "ball",
                                             "banana",     "bananas", "glass",   "soapdispenser",
                                             "sodabottle", "sprayer", "squeezer"};
  return wrapped.count(shape) > 0;
}

void check_body_name(const std::string& name) {
  if (name.empty())
    throw Error("the body name must not be empty").field("ObjectPlacement.body_name");
  if (name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
      std::string::npos)
    throw Error("the body name '" + name + "' may only use letters, digits, '_', '-' and '.'")
        .field("ObjectPlacement.body_name");
}

// Support feet: MuJoCo 2.2 collides a mesh with a box (a table top) through libccd with ONE
// contact point, so a flat-bottomed mesh on a box rocks between rim points forever. Small spheres
// at the extremes of the object's footprint (the vertices within 1 mm of its bottom), protruding
// 1 mm below the mesh, rest on dedicated sphere-box / sphere-plane contacts instead. The feet
// have no torsional friction (condim 3): four spread feet resist turning by sliding friction.
std::vector<Eigen::Vector3d> support_feet(const std::vector<ObjectPart>& parts, double radius) {
  std::vector<Eigen::Vector2d> footprint;
  for (const ObjectPart& part : parts) {
    for (const Eigen::Vector3d& p : part.mesh.positions) {
      if (p.z() < 1e-3) footprint.emplace_back(p.x(), p.y());
    }
  }
  if (footprint.empty()) return {};
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : footprint) centre += p;
  centre /= static_cast<double>(footprint.size());
  // At most four feet spanning the footprint — every foot is a contact the solver pays for on
  // every step (docs/tuning.md#support-feet): the two points farthest apart, then on
  // each side of the line through them the point farthest from it. For a box these are its
  // corners, for a disc two diameters, for a crescent (banana) its tips and the middles of its
  // curves.
  auto farthest = [&](auto&& score) {
    const Eigen::Vector2d* best = &footprint.front();
    for (const auto& p : footprint)
      if (score(p) > score(*best)) best = &p;
    return *best;
  };
  const Eigen::Vector2d first =
      farthest([&](const Eigen::Vector2d& p) { return (p - centre).norm(); });
  const Eigen::Vector2d second =
      farthest([&](const Eigen::Vector2d& p) { return (p - first).norm(); });
  const Eigen::Vector2d along = (second - first).normalized();
  const Eigen::Vector2d across(-along.y(), along.x());
  auto side_distance = [&](const Eigen::Vector2d& p) { return (p - first).dot(across); };
  const Eigen::Vector2d left = farthest(side_distance);
  const Eigen::Vector2d right =
      farthest([&](const Eigen::Vector2d& p) { return -side_distance(p); });
  std::vector<Eigen::Vector3d> feet;
  for (Eigen::Vector2d best : {first, left, second, right}) {
    const Eigen::Vector2d inward = centre - best;
    if (inward.norm() > radius) best += inward.normalized() * radius;
    const Eigen::Vector3d foot(best.x(), best.y(), radius - 0.001);
    const bool repeated = std::any_of(feet.begin(), feet.end(), [&](const Eigen::Vector3d& f) {
      return (f - foot).norm() < 2 * radius;
    });
    if (!repeated) feet.push_back(foot);
  }
  return feet;
}

}  // namespace

void ObjectFragmentOptions::check() const {
  if (segments < 8 || segments > 256)
    throw Error("segments must be within 8..256").field("ObjectFragmentOptions.segments");
  if (texture_size < 16 || texture_size > 1024)
    throw Error("texture_size must be within 16..1024").field("ObjectFragmentOptions.texture_size");
  if (!(variation_hue_degrees >= 0 && variation_hue_degrees <= 180))
    throw Error("must be within 0..180").field("ObjectFragmentOptions.variation_hue_degrees");
  if (!(variation_relative >= 0 && variation_relative <= 1))
    throw Error("must be within 0..1").field("ObjectFragmentOptions.variation_relative");
}

ObjectSpec vary_object(const ObjectSpec& spec, std::uint64_t variation_seed,
                       const ObjectFragmentOptions& options) {
  if (variation_seed == 0) return spec;
  ObjectSpec out = spec;
  const double hue = options.variation_hue_degrees;
  const double rel = options.variation_relative;
  const std::uint64_t s = mix(variation_seed);
  out.texture.base = vary_colour(spec.texture.base, mix(s + 1), hue, rel);
  out.texture.secondary = vary_colour(spec.texture.secondary, mix(s + 2), hue, rel);
  out.texture.accent = vary_colour(spec.texture.accent, mix(s + 3), hue, rel);
  out.detail = vary_colour(spec.detail, mix(s + 4), hue, rel);
  // The texture seed stays: one real object keeps its print and pattern from day to day.
  return out;
}

MjcfFragment object_fragment(const ObjectSpec& catalogue_spec, const ObjectPlacement& placement,
                             const ObjectFragmentOptions& options) {
  options.check();
  check_body_name(placement.body_name);
  catalogue_spec.check();
  const ObjectSpec spec = vary_object(catalogue_spec, placement.variation_seed, options);
  const std::string& b = placement.body_name;
  const bool user = spec.user_mesh != nullptr;  // a user object: its own mesh and texture
  const std::vector<ObjectPart> parts =
      user ? user_mesh_parts(spec) : build_parts(spec, options.segments);

  double total_volume = 0;
  for (const ObjectPart& p : parts) total_volume += volume(p.mesh);
  if (!(total_volume > 0)) throw Error("the object's parts enclose no volume").field("shape");

  MjcfFragment f;
  TextureSpec texture = spec.texture;
  texture.height = options.texture_size;
  texture.width = wraps(spec.shape) ? 2 * options.texture_size : options.texture_size;
  f.files.emplace_back(b + "_texture.png", user && !spec.user_mesh->texture_png.empty()
                                               ? spec.user_mesh->texture_png
                                               : encode_png(make_texture(texture)));

  std::ostringstream assets;
  assets << "  <texture name=\"" << b << "_texture\" type=\"2d\" file=\"" << b
         << "_texture.png\"/>\n"
         << "  <material name=\"" << b << "_textured\" texture=\"" << b << "_texture\" "
         << material_attributes({1, 1, 1}, spec.material) << "/>\n"
         << "  <material name=\"" << b << "_detail\" "
         << material_attributes(spec.detail, spec.detail_material) << "/>\n"
         << "  <material name=\"" << b << "_dark\" rgba=\"0.05 0.05 0.05 1\" specular=\"0.5\"/>\n";
  // See-through and metal parts, only for objects that have them (the others keep their MJCF).
  auto uses = [&](PartSurface surface) {
    return std::any_of(parts.begin(), parts.end(),
                       [&](const ObjectPart& p) { return p.surface == surface; });
  };
  if (uses(PartSurface::clear))
    assets << "  <material name=\"" << b << "_clear\" "
           << material_attributes(spec.texture.secondary, material_preset("glass")) << "/>\n";
  if (uses(PartSurface::metal))
    assets << "  <material name=\"" << b << "_metal\" "
           << material_attributes({0.72, 0.73, 0.76}, material_preset("metal")) << "/>\n";

  std::ostringstream body;
  body.precision(9);
  const Eigen::Vector4d q = placement.quaternion.normalized();
  body << "  <body name=\"" << b << "\" pos=\"" << placement.position.x() << ' '
       << placement.position.y() << ' ' << placement.position.z() << "\" quat=\"" << q[0] << ' '
       << q[1] << ' ' << q[2] << ' ' << q[3] << "\">\n";
  if (placement.free_joint) body << "    <freejoint name=\"" << b << "_joint\"/>\n";
  for (const ObjectPart& p : parts) {
    const std::string mesh = b + "_" + p.name;
    f.files.emplace_back(mesh + ".obj", to_obj(p.mesh));
    assets << "  <mesh name=\"" << mesh << "\" file=\"" << mesh << ".obj\"/>\n";
    static const char* const suffixes[] = {"_textured", "_detail", "_dark", "_clear", "_metal"};
    const char* material = suffixes[static_cast<int>(p.surface)];
    body << "    <geom name=\"" << mesh << "\" type=\"mesh\" mesh=\"" << mesh << "\" material=\""
         << b << material << "\" group=\"2\" condim=\"4\" friction=\"" << spec.friction
         << " 0.01 0.001\" mass=\"" << spec.mass * volume(p.mesh) / total_volume << "\"/>\n";
  }
  const double foot_radius = 0.002;
  const std::vector<Eigen::Vector3d> feet = support_feet(parts, foot_radius);
  for (std::size_t k = 0; k < feet.size(); ++k) {
    body << "    <geom name=\"" << b << "_foot_" << k << "\" type=\"sphere\" size=\"" << foot_radius
         << "\" pos=\"" << feet[k].x() << ' ' << feet[k].y() << ' ' << feet[k].z()
         << "\" group=\"3\" condim=\"3\" friction=\"" << spec.friction
         << " 0.01 0.001\" density=\"0\" rgba=\"0.5 0.5 0.5 1\"/>\n";
  }
  body << "  </body>\n";
  f.assets = assets.str();
  f.worldbody = body.str();
  return f;
}

}  // namespace icub::sim
