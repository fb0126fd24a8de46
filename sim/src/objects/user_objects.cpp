#include "sim/objects/user_objects.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "common/error.hpp"
#include "common/strict_yaml.hpp"

namespace icub::sim {
namespace {

namespace fs = std::filesystem;

// "+x" → (1, 0, 0), "-z" → (0, 0, −1).
Eigen::Vector3d parse_axis(const YAML::Node& node, const std::string& field,
                           const yaml::YamlContext& context) {
  const std::string text = yaml::as_string(node, field, context);
  if (text.size() != 2 || (text[0] != '+' && text[0] != '-') || text[1] < 'x' || text[1] > 'z')
    context.fail(node, field, "expected one of +x, -x, +y, -y, +z, -z, got '" + text + "'");
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[text[1] - 'x'] = text[0] == '+' ? 1.0 : -1.0;
  return axis;
}

Colour parse_colour(const YAML::Node& node, const std::string& field,
                    const yaml::YamlContext& context) {
  const std::string text = yaml::as_string(node, field, context);
  if (text.size() != 7 || text[0] != '#' ||
      text.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos)
    context.fail(node, field, "expected a colour \"#rrggbb\", got '" + text + "'");
  auto channel = [&](int i) { return std::stoi(text.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
  return {channel(0), channel(1), channel(2)};
}

bool valid_name(const std::string& name) {
  return !name.empty() &&
         name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos;
}

// A file named in the YAML, relative to the YAML's folder.
std::string beside(const std::string& yaml_path, const std::string& name) {
  const fs::path path(name);
  return path.is_absolute() ? name : (fs::path(yaml_path).parent_path() / path).string();
}

// The PNG's bytes, refused before decoding when larger than the limits (IHDR width and height).
std::string read_texture(const std::string& path, const UserObjectLimits& limits) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw Error("cannot read the texture: " + error.message()).file(path).field("texture");
  if (size > limits.max_texture_bytes)
    throw Error("the texture has " + std::to_string(size) + " bytes, more than " +
                std::to_string(limits.max_texture_bytes))
        .file(path)
        .field("texture");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  std::ifstream in(path, std::ios::binary);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size)))
    throw Error("cannot read the texture").file(path).field("texture");
  static const char signature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 33 || bytes.compare(0, 8, signature) != 0 || bytes.compare(12, 4, "IHDR") != 0)
    throw Error("the texture is not a PNG file").file(path).field("texture");
  const auto big_endian = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(bytes[at])) << 24) |
           (std::uint32_t(std::uint8_t(bytes[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(bytes[at + 2])) << 8) |
           std::uint32_t(std::uint8_t(bytes[at + 3]));
  };
  const std::uint32_t width = big_endian(16), height = big_endian(20);
  const auto side = static_cast<std::uint32_t>(limits.max_texture_side);
  if (width == 0 || height == 0 || width > side || height > side)
    throw Error("the texture is " + std::to_string(width) + "x" + std::to_string(height) +
                " pixels; each side must be 1.." + std::to_string(side))
        .file(path)
        .field("texture");
  const std::vector<uchar> buffer(bytes.begin(), bytes.end());
  if (cv::imdecode(buffer, cv::IMREAD_UNCHANGED).empty())
    throw Error("the PNG texture cannot be decoded").file(path).field("texture");
  return bytes;
}

// Rotates (up → +z, forward → +x), scales, turns a clockwise mesh outward and moves the bottom
// centre of its bounding box to the origin.
void normalise(Mesh& mesh, const Eigen::Vector3d& up, const Eigen::Vector3d& forward,
               const Eigen::Vector3d& scale) {
  Eigen::Matrix3d rotation;
  rotation.row(0) = forward.transpose();
  rotation.row(1) = up.cross(forward).transpose();
  rotation.row(2) = up.transpose();
  mesh.rotate(rotation);
  mesh.scale(scale);
  if (volume(mesh) < 0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  const Eigen::Vector3d low = bounds_min(mesh), high = bounds_max(mesh);
  mesh.translate(-Eigen::Vector3d(0.5 * (low.x() + high.x()), 0.5 * (low.y() + high.y()), low.z()));
}

// MuJoCo welds equal positions and refuses a mesh in which an edge runs twice in one direction
// (faces wound against their neighbours); say so naming the file, before MuJoCo names a body.
void check_orientation(const Mesh& mesh, const std::string& mesh_file) {
  std::map<std::array<double, 3>, int> welded;
  std::vector<int> id(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d& p = mesh.positions[i];
    id[i] = welded.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, int(welded.size()))
                .first->second;
  }
  std::set<std::pair<int, int>> edges;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = id[std::size_t(mesh.triangles[t][std::size_t(k)])];
      const int b = id[std::size_t(mesh.triangles[t][std::size_t((k + 1) % 3)])];
      if (a != b && !edges.insert({a, b}).second)
        throw Error("triangle " + std::to_string(t + 1) +
                    " is wound against a neighbour (an edge runs twice in one direction); "
                    "MuJoCo refuses such meshes")
            .file(mesh_file)
            .field("mesh");
    }
  }
}

// `default_instance` maps the object's category to its instance when the YAML gives none.
ObjectSpec read_object(const std::string& yaml_path, int default_id,
                       const std::function<int(const std::string&)>& default_instance,
                       const UserObjectLimits& limits) {
  const yaml::YamlContext context{yaml_path};
  const YAML::Node root =
      yaml::load_yaml(yaml::read_yaml_file(yaml_path, "user object"), yaml_path);
  yaml::MapReader map(root, "", context);
  auto required = [&](const std::string& key) {
    const YAML::Node node = map.take(key);
    if (!node) context.fail(root, key, "missing key '" + key + "'");
    return node;
  };
  auto name_field = [&](const YAML::Node& node, const std::string& key) {
    const std::string text = yaml::as_string(node, key, context);
    if (!valid_name(text))
      context.fail(node, key, "expected lower-case letters, digits and '_', got '" + text + "'");
    return text;
  };

  ObjectSpec spec;
  spec.set = kUserObjectSet;
  spec.shape = kUserMeshShape;
  auto user = std::make_shared<UserMesh>();
  user->yaml_file = yaml_path;
  const YAML::Node mesh_node = required("mesh");
  user->mesh_file = beside(yaml_path, yaml::as_string(mesh_node, "mesh", context));
  spec.category = name_field(required("category"), "category");
  spec.mass = yaml::as_number(required("mass"), "mass", context, {0.005, 2.0});
  spec.name = fs::path(yaml_path).stem().string();
  if (const YAML::Node n = map.take("name")) spec.name = name_field(n, "name");
  if (!valid_name(spec.name))
    context.fail(root, "name",
                 "the file name '" + spec.name +
                     "' is not a catalogue name (lower-case letters, digits, '_'): give 'name:'");
  spec.id = default_id;
  if (const YAML::Node n = map.take("id"))
    spec.id = yaml::as_int(n, "id", context, segmentation_id::first_user_object,
                           segmentation_id::last_user_object);
  spec.instance = default_instance(spec.category);
  if (const YAML::Node n = map.take("instance"))
    spec.instance = yaml::as_int(n, "instance", context, 1, 9999);
  if (const YAML::Node n = map.take("friction"))
    spec.friction = yaml::as_number(n, "friction", context, {0.05, 3.0});
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  if (const YAML::Node n = map.take("scale")) {
    const yaml::NumberRange positive{0, 1e6, yaml::Bound::open, yaml::Bound::closed};
    if (n.IsSequence()) {
      const std::vector<double> s = yaml::as_numbers(n, "scale", context, {3}, positive);
      scale = Eigen::Vector3d(s[0], s[1], s[2]);
    } else {
      scale.setConstant(yaml::as_number(n, "scale", context, positive));
    }
  }
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), forward = Eigen::Vector3d::UnitX();
  const YAML::Node up_node = map.take("up_axis"), forward_node = map.take("forward_axis");
  if (up_node) up = parse_axis(up_node, "up_axis", context);
  if (forward_node) forward = parse_axis(forward_node, "forward_axis", context);
  if (std::abs(up.dot(forward)) > 0.5)
    context.fail(forward_node ? forward_node : up_node, forward_node ? "forward_axis" : "up_axis",
                 "the up and forward axes must be perpendicular");
  if (const YAML::Node n = map.take("colour"))
    spec.texture.base = parse_colour(n, "colour", context);
  spec.texture.pattern = Pattern::solid;
  if (const YAML::Node n = map.take("texture")) {
    user->texture_file = beside(yaml_path, yaml::as_string(n, "texture", context));
    user->texture_png = read_texture(user->texture_file, limits);
  }
  map.finish();

  user->mesh = read_mesh_file(user->mesh_file, limits.mesh);
  normalise(user->mesh, up, forward, scale);
  check_orientation(user->mesh, user->mesh_file);
  if (!(volume(user->mesh) > 1e-9))
    throw Error("the mesh encloses no volume (it must be a closed surface)")
        .file(user->mesh_file)
        .field("mesh");
  spec.size = bounds_max(user->mesh) - bounds_min(user->mesh);
  for (int k = 0; k < 3; ++k) {
    if (!(spec.size[k] >= 0.01 && spec.size[k] <= 0.5)) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "the scaled mesh measures %.4g x %.4g x %.4g m; each extent must be "
                    "0.01..0.5 m (set 'scale': mesh units to metres)",
                    spec.size.x(), spec.size.y(), spec.size.z());
      context.fail(root["scale"] ? root["scale"] : mesh_node, "scale", text);
    }
  }
  spec.user_mesh = std::move(user);
  try {
    spec.check();
  } catch (const Error& e) {
    context.fail(root, e.field().value_or("(top)"), e.message());
  }
  return spec;
}

}  // namespace

ObjectSpec read_user_object(const std::string& yaml_path, int default_id, int default_instance,
                            const UserObjectLimits& limits) {
  return read_object(
      yaml_path, default_id, [&](const std::string&) { return default_instance; }, limits);
}

std::vector<ObjectSpec> read_user_objects(const std::string& directory,
                                          const UserObjectLimits& limits) {
  std::error_code error;
  if (!fs::is_directory(directory, error))
    throw Error("not a folder of user objects").file(directory).field("objects");
  std::vector<std::string> files;
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    const fs::path& path = it->path();
    if (path.extension() == ".yaml" && it->is_regular_file()) {
      if (static_cast<int>(files.size()) >= limits.max_objects)
        throw Error("more than " + std::to_string(limits.max_objects) + " object files")
            .file(directory)
            .field("objects");
      files.push_back(path.string());
    }
  }
  if (error)
    throw Error("cannot list the folder: " + error.message()).file(directory).field("objects");
  if (files.empty())
    throw Error("the folder has no object files (*.yaml)").file(directory).field("objects");
  std::sort(files.begin(), files.end());

  std::vector<ObjectSpec> objects;
  std::map<std::string, std::string> file_of_name;
  std::map<int, std::string> file_of_id;
  std::map<std::pair<std::string, int>, std::string> file_of_instance;
  std::map<std::string, int> count_in_category;
  for (std::size_t i = 0; i < files.size(); ++i) {
    ObjectSpec spec = read_object(
        files[i], segmentation_id::first_user_object + int(i),
        [&](const std::string& category) { return count_in_category[category] + 1; }, limits);
    ++count_in_category[spec.category];
    const auto repeated = [&](const std::string& field, const std::string& what,
                              const std::string& other) {
      throw Error(what + " is also given by " + other).file(files[i]).field(field);
    };
    if (auto [it, added] = file_of_name.emplace(spec.name, files[i]); !added)
      repeated("name", "the name '" + spec.name + "'", it->second);
    if (auto [it, added] = file_of_id.emplace(spec.id, files[i]); !added)
      repeated("id", "the id " + std::to_string(spec.id), it->second);
    if (auto [it, added] =
            file_of_instance.emplace(std::pair(spec.category, spec.instance), files[i]);
        !added)
      repeated("instance",
               "instance " + std::to_string(spec.instance) + " of '" + spec.category + "'",
               it->second);
    objects.push_back(std::move(spec));
  }
  return objects;
}

std::vector<ObjectPart> user_mesh_parts(const ObjectSpec& spec) {
  if (!spec.user_mesh) throw Error("the object has no user mesh").field("shape");
  ObjectPart part;
  part.name = "body";
  part.mesh = spec.user_mesh->mesh;
  part.surface = PartSurface::textured;
  return {part};
}

ObjectCatalogue ObjectCatalogue::with_user_objects(const std::string& directory) const {
  ObjectCatalogue merged = *this;
  for (ObjectSpec& spec : read_user_objects(directory)) {
    for (const ObjectSpec& o : objects_) {
      if (o.name == spec.name)
        throw Error("the name '" + spec.name + "' is already a catalogue object's")
            .file(spec.user_mesh->yaml_file)
            .field("name");
      if (o.id == spec.id)
        throw Error("the id " + std::to_string(spec.id) + " is already '" + o.name + "''s")
            .file(spec.user_mesh->yaml_file)
            .field("id");
    }
    merged.objects_.push_back(std::move(spec));
  }
  return merged;
}

void use_user_objects(const std::string& directory) {
  static std::mutex mutex;
  static std::set<std::string> installed;
  const std::lock_guard lock(mutex);
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(directory, error);
  const std::string key = error ? directory : canonical.string();
  if (installed.count(key)) return;
  ObjectCatalogue::install(ObjectCatalogue::builtin().with_user_objects(directory));
  installed.insert(key);
}

}  // namespace icub::sim
