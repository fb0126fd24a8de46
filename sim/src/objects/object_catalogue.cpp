#include "sim/objects/object_catalogue.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <fstream>
#include <list>
#include <mutex>
#include <set>
#include <sstream>
#include <type_traits>

#include "common/error.hpp"
#include "common/strict_yaml.hpp"
#include "sim/objects/object_shapes.hpp"

#ifndef ICUB_TWIN_MODELS_DIR
#error "ICUB_TWIN_MODELS_DIR must point at the models/ folder"
#endif

namespace icub::sim {
namespace {

// Parsing context: the file name, so every error can say where it is.
struct Reader {
  std::string source;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const {
    Error e(message);
    e.file(source).field(field);
    if (node.IsDefined() && node.Mark().line >= 0) e.line(node.Mark().line + 1);
    throw e;
  }

  template <typename T>
  T scalar(const YAML::Node& node, const std::string& field, const char* what) const {
    if (!node.IsScalar()) fail(node, field, std::string("expected ") + what);
    T value{};
    try {
      value = node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, field, std::string("expected ") + what + ", got '" + node.Scalar() + "'");
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value) || std::abs(value) > yaml::kLargestNumber)
        fail(node, field,
             std::string("expected a finite ") + what + ", got '" + node.Scalar() + "'");
    }
    return value;
  }

  Colour colour(const YAML::Node& node, const std::string& field) const {
    const std::string text = scalar<std::string>(node, field, "a colour \"#rrggbb\"");
    if (text.size() != 7 || text[0] != '#' ||
        text.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos)
      fail(node, field, "expected a colour \"#rrggbb\", got '" + text + "'");
    auto channel = [&](int i) { return std::stoi(text.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
    return {channel(0), channel(1), channel(2)};
  }

  // A key that is itself a list or a mapping would make yaml-cpp throw its own exception.
  std::string key_text(const YAML::Node& key, const std::string& field) const {
    if (!key.IsScalar()) fail(key, field.empty() ? "(top)" : field, "expected a key");
    return key.Scalar();
  }

  void only_keys(const YAML::Node& map, const std::string& field,
                 const std::set<std::string>& allowed) const {
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string key = key_text(kv.first, field);
      if (!allowed.count(key)) fail(kv.first, field + "." + key, "unknown key '" + key + "'");
      if (!seen.insert(key).second) fail(kv.first, field + "." + key, "the key is given twice");
    }
  }

  TextureSpec texture(const YAML::Node& node, const std::string& field) const {
    if (!node.IsMap()) fail(node, field, "expected a map (pattern, base, secondary, ...)");
    only_keys(node, field,
              {"pattern", "base", "secondary", "accent", "scale", "angle", "text", "seed"});
    TextureSpec t;
    if (node["pattern"]) {
      try {
        t.pattern =
            parse_pattern(scalar<std::string>(node["pattern"], field + ".pattern", "a name"));
      } catch (const Error& e) {
        fail(node["pattern"], field + ".pattern", e.message());
      }
    }
    if (node["base"]) t.base = colour(node["base"], field + ".base");
    if (node["secondary"]) t.secondary = colour(node["secondary"], field + ".secondary");
    if (node["accent"]) t.accent = colour(node["accent"], field + ".accent");
    if (node["scale"]) t.scale = scalar<double>(node["scale"], field + ".scale", "a number");
    if (node["angle"]) t.angle = scalar<double>(node["angle"], field + ".angle", "a number");
    if (node["text"]) t.text = scalar<std::string>(node["text"], field + ".text", "a string");
    if (node["seed"]) t.seed = scalar<std::uint64_t>(node["seed"], field + ".seed", "an integer");
    return t;
  }

  SurfaceMaterial material(const YAML::Node& node, const std::string& field) const {
    if (!node.IsMap()) fail(node, field, "expected a map (finish, specular, shininess, ...)");
    only_keys(node, field, {"finish", "specular", "shininess", "reflectance", "alpha"});
    SurfaceMaterial m;
    if (node["finish"]) {
      try {
        m = material_preset(scalar<std::string>(node["finish"], field + ".finish", "a name"));
      } catch (const Error& e) {
        fail(node["finish"], field + ".finish", e.message());
      }
    }
    for (auto [key, value] : {std::pair{"specular", &m.specular},
                              {"shininess", &m.shininess},
                              {"reflectance", &m.reflectance},
                              {"alpha", &m.alpha}}) {
      if (node[key]) *value = scalar<double>(node[key], field + "." + key, "a number");
    }
    try {
      m.check();
    } catch (const Error& e) {
      const std::string sub = e.field().value_or("");
      fail(node[sub].IsDefined() ? node[sub] : node, field + "." + sub, e.message());
    }
    return m;
  }

  ObjectSpec object(const YAML::Node& node, const std::string& field) const {
    if (!node.IsMap()) fail(node, field, "expected a map describing an object");
    only_keys(node, field,
              {"name", "id", "set", "category", "instance", "shape", "size", "mass", "friction",
               "params", "texture", "detail", "material", "detail_material"});
    auto required = [&](const char* key) {
      if (!node[key]) fail(node, field + "." + key, std::string("missing key '") + key + "'");
      return node[key];
    };
    ObjectSpec o;
    o.name = scalar<std::string>(required("name"), field + ".name", "a name");
    o.id = scalar<int>(required("id"), field + ".id", "an integer");
    o.set = scalar<std::string>(required("set"), field + ".set", "a set name");
    o.category = scalar<std::string>(required("category"), field + ".category", "a name");
    o.instance = scalar<int>(required("instance"), field + ".instance", "an integer");
    o.shape = scalar<std::string>(required("shape"), field + ".shape", "a shape name");
    const YAML::Node size = required("size");
    if (!size.IsSequence() || size.size() != 3) fail(size, field + ".size", "expected [x, y, z]");
    for (int k = 0; k < 3; ++k) o.size[k] = scalar<double>(size[k], field + ".size", "a number");
    o.mass = scalar<double>(required("mass"), field + ".mass", "a number");
    o.friction = scalar<double>(required("friction"), field + ".friction", "a number");
    if (const YAML::Node params = node["params"]) {
      if (!params.IsMap()) fail(params, field + ".params", "expected a map of numbers");
      for (const auto& kv : params) {
        const std::string key = key_text(kv.first, field + ".params");
        o.shape_params[key] = scalar<double>(kv.second, field + ".params." + key, "a number");
      }
    }
    o.texture = texture(required("texture"), field + ".texture");
    if (node["detail"]) o.detail = colour(node["detail"], field + ".detail");
    if (node["material"]) o.material = material(node["material"], field + ".material");
    if (node["detail_material"])
      o.detail_material = material(node["detail_material"], field + ".detail_material");
    try {
      o.check();
    } catch (const Error& e) {
      const std::string sub = e.field().value_or("");
      const YAML::Node at = node[sub.substr(0, sub.find('.'))];
      fail(at ? at : node, field + (sub.empty() ? "" : "." + sub), e.message());
    }
    return o;
  }
};

}  // namespace

void SurfaceMaterial::check() const {
  for (auto [key, value] :
       {std::pair{"specular", specular}, {"shininess", shininess}, {"reflectance", reflectance}}) {
    if (!(value >= 0 && value <= 1))
      throw Error(std::string(key) + " must be within 0..1").field(key);
  }
  if (!(alpha >= 0.05 && alpha <= 1)) throw Error("alpha must be within 0.05..1").field("alpha");
}

SurfaceMaterial material_preset(const std::string& finish) {
  if (finish == "matte") return {.specular = 0.05, .shininess = 0.05, .reflectance = 0, .alpha = 1};
  if (finish == "plastic") return {};
  if (finish == "glossy") return {.specular = 0.6, .shininess = 0.8, .reflectance = 0, .alpha = 1};
  if (finish == "metal") return {.specular = 1, .shininess = 0.9, .reflectance = 0, .alpha = 1};
  if (finish == "glass")
    return {.specular = 0.9, .shininess = 0.95, .reflectance = 0, .alpha = 0.35};
  throw Error("unknown finish '" + finish + "' (matte, plastic, glossy, metal, glass)")
      .field("finish");
}

void ObjectSpec::check() const {
  if (name.empty() ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    throw Error("name must be non-empty lower-case letters, digits and '_'").field("name");
  if (id < segmentation_id::first_object)
    throw Error("id must be at least " + std::to_string(segmentation_id::first_object) +
                " (lower ids are reserved for background, robot, table, room, demonstrator)")
        .field("id");
  const bool user = set == "user";  // user_objects.hpp
  static const std::array<std::string, 4> catalogue_sets{"categorization", "icubworld1", "icwt",
                                                         kScenerySet};
  if (!user &&
      std::find(catalogue_sets.begin(), catalogue_sets.end(), set) == catalogue_sets.end()) {
    std::string listed;
    for (const std::string& name : catalogue_sets)
      listed += (listed.empty() ? "'" : ", '") + name + "'";
    throw Error("set must be one of " + listed + ", not '" + set + "'").field("set");
  }
  if (category.empty()) throw Error("category must not be empty").field("category");
  if (instance < 1) throw Error("instance must be at least 1").field("instance");
  if (user != (shape == "user_mesh") || user != (user_mesh != nullptr))
    throw Error("user objects (set 'user') and only they have shape 'user_mesh' and a mesh")
        .field("shape");
  static const std::map<std::string, double> no_parameters;
  const std::map<std::string, double>* defaults = &no_parameters;
  try {
    if (!user) defaults = &shape_defaults(shape);
  } catch (const Error& e) {
    throw Error(e.message()).field("shape");
  }
  for (const auto& [key, value] : shape_params) {
    if (!defaults->count(key))
      throw Error("shape '" + shape + "' has no parameter '" + key + "'").field("params." + key);
  }
  for (int k = 0; k < 3; ++k) {
    if (!(size[k] >= 0.01 && size[k] <= 0.5))
      throw Error("each size must be within 0.01..0.5 m").field("size");
  }
  if (!(mass >= 0.005 && mass <= 2.0)) throw Error("mass must be within 0.005..2 kg").field("mass");
  if (!(friction >= 0.05 && friction <= 3.0))
    throw Error("friction must be within 0.05..3").field("friction");
  texture.check();
  for (auto [key, m] : {std::pair{"material", &material}, {"detail_material", &detail_material}}) {
    try {
      m->check();
    } catch (const Error& e) {
      throw Error(e.message()).field(std::string(key) + "." + e.field().value_or(""));
    }
  }
}

ObjectCatalogue ObjectCatalogue::load(const std::string& path) {
  return parse(yaml::read_yaml_file(path, "object catalogue"), path);
}

ObjectCatalogue ObjectCatalogue::parse(const std::string& yaml_text, const std::string& source) {
  const Reader reader{source};
  const YAML::Node root = yaml::load_yaml(yaml_text, source);
  if (!root.IsMap() || !root["objects"] || !root["objects"].IsSequence())
    reader.fail(root, "objects", "the catalogue needs a top-level 'objects:' list");
  reader.only_keys(root, "", {"objects"});
  ObjectCatalogue catalogue;
  std::set<std::string> names;
  std::set<int> ids;
  std::set<std::tuple<std::string, std::string, int>> instances;
  int index = 0;
  for (const YAML::Node& node : root["objects"]) {
    const std::string field = "objects[" + std::to_string(index++) + "]";
    ObjectSpec o = reader.object(node, field);
    if (!names.insert(o.name).second)
      reader.fail(node["name"], field + ".name", "repeated name '" + o.name + "'");
    if (!ids.insert(o.id).second)
      reader.fail(node["id"], field + ".id", "repeated id " + std::to_string(o.id));
    if (!instances.insert({o.set, o.category, o.instance}).second)
      reader.fail(node["instance"], field + ".instance", "repeated instance of " + o.category);
    catalogue.objects_.push_back(std::move(o));
  }
  if (catalogue.objects_.empty()) reader.fail(root["objects"], "objects", "no objects");
  return catalogue;
}

std::string ObjectCatalogue::builtin_path() {
  return std::string(ICUB_TWIN_MODELS_DIR) + "/objects/catalogue.yaml";
}

namespace {
std::atomic<const ObjectCatalogue*> installed_catalogue{nullptr};
}

const ObjectCatalogue& ObjectCatalogue::builtin() {
  if (const ObjectCatalogue* installed = installed_catalogue.load()) return *installed;
  static const ObjectCatalogue catalogue = load(builtin_path());
  return catalogue;
}

void ObjectCatalogue::install(ObjectCatalogue catalogue) {
  // Kept for the process's lifetime: references into earlier catalogues stay valid.
  static std::mutex mutex;
  static std::list<ObjectCatalogue> kept;
  const std::lock_guard lock(mutex);
  kept.push_back(std::move(catalogue));
  installed_catalogue.store(&kept.back());
}

bool ObjectCatalogue::contains(const std::string& name) const {
  return std::any_of(objects_.begin(), objects_.end(),
                     [&](const ObjectSpec& o) { return o.name == name; });
}

const ObjectSpec& ObjectCatalogue::get(const std::string& name) const {
  for (const ObjectSpec& o : objects_) {
    if (o.name == name) return o;
  }
  std::vector<std::string> all;
  for (const ObjectSpec& o : objects_) all.push_back(o.name);
  std::string hint;
  for (const std::string& n : close_names(name, all)) hint += (hint.empty() ? "" : ", ") + n;
  throw Error("unknown object '" + name + "'; close names: " + hint).field("object");
}

const ObjectSpec& ObjectCatalogue::by_id(int id) const {
  for (const ObjectSpec& o : objects_) {
    if (o.id == id) return o;
  }
  throw Error("no catalogue object has id " + std::to_string(id)).field("id");
}

std::vector<std::string> ObjectCatalogue::categories(const std::string& set) const {
  std::vector<std::string> out;
  for (const ObjectSpec& o : objects_) {
    if ((set.empty() || o.set == set) && std::find(out.begin(), out.end(), o.category) == out.end())
      out.push_back(o.category);
  }
  return out;
}

std::vector<const ObjectSpec*> ObjectCatalogue::in_category(const std::string& category,
                                                            const std::string& set) const {
  std::vector<const ObjectSpec*> out;
  for (const ObjectSpec& o : objects_) {
    if (o.category == category && (set.empty() || o.set == set)) out.push_back(&o);
  }
  std::stable_sort(out.begin(), out.end(), [](const ObjectSpec* a, const ObjectSpec* b) {
    return a->set != b->set ? a->set < b->set : a->instance < b->instance;
  });
  return out;
}

std::vector<const ObjectSpec*> ObjectCatalogue::in_set(const std::string& set) const {
  std::vector<const ObjectSpec*> out;
  for (const ObjectSpec& o : objects_) {
    if (o.set == set) out.push_back(&o);
  }
  return out;
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::vector<std::string> close_names(const std::string& name,
                                     const std::vector<std::string>& candidates, int count) {
  std::vector<std::pair<int, std::string>> scored;
  for (const std::string& c : candidates) {
    std::size_t prefix = 0;
    while (prefix < std::min(c.size(), name.size()) && c[prefix] == name[prefix]) ++prefix;
    const bool contains = !name.empty() && c.find(name) != std::string::npos;
    scored.emplace_back(edit_distance(name, c) - (contains ? 100 : 0) - static_cast<int>(prefix),
                        c);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (int i = 0; i < count && i < static_cast<int>(scored.size()); ++i)
    out.push_back(scored[i].second);
  return out;
}

}  // namespace icub::sim
