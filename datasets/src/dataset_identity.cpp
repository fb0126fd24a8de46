#include "datasets/dataset_identity.hpp"

#include <algorithm>
#include <fstream>
#include <span>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "common/fnv1a.hpp"
#include "common/json_errors.hpp"
#include "datasets/sequence_record.hpp"
#include "sim/lab/lab_photos.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::datasets {
namespace fs = std::filesystem;
namespace {

// The version of the on-disk format: 2 adds the records' file lists and this file's inputs; 3
// writes transformations as the released tree and records its categories, instances and cue.
constexpr int kFormatVersion = 3;

// The inputs are compared in this order; the first that differs is the one reported.
constexpr const char* kIdentityKeys[] = {"preset",
                                         "seed",
                                         "frames",
                                         "resolution",
                                         "scene",
                                         "png_compression",
                                         "jpeg_quality",
                                         "format",
                                         "categories",
                                         "instances",
                                         "sets",
                                         "cue",
                                         "masks",
                                         "depth",
                                         "sequences",
                                         "default_scene",
                                         "backgrounds",
                                         "objects",
                                         "generator_version"};

nlohmann::json scene_identity(const fs::path& scene) {
  if (scene.empty()) return "none";
  std::ifstream in(scene, std::ios::binary);
  std::stringstream content;
  content << in.rdbuf();
  if (!in) throw Error("cannot read the scene file").file(scene.string()).field("scene");
  return {{"path", scene.string()}, {"fnv1a64", fnv1a64_hex(fnv1a64(content.str()))}};
}

// A user-object folder by its content: every file below it (sorted relative path and bytes).
nlohmann::json objects_identity(const fs::path& folder) {
  if (folder.empty()) return "none";
  std::vector<fs::path> files;
  std::error_code error;
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end;
       it.increment(error)) {
    if (it->is_regular_file()) files.push_back(fs::relative(it->path(), folder));
    if (files.size() > 100000) throw Error("too many files").file(folder.string()).field("objects");
  }
  if (error) throw Error("cannot list: " + error.message()).file(folder.string()).field("objects");
  std::sort(files.begin(), files.end());
  std::uint64_t hash = kFnv1a64OffsetBasis;
  std::vector<char> chunk(1 << 16);
  for (const fs::path& file : files) {
    const std::string name = file.generic_string();
    hash = fnv1a64(std::span(reinterpret_cast<const unsigned char*>(name.c_str()), name.size() + 1),
                   hash);
    std::ifstream in(folder / file, std::ios::binary);
    while (in.read(chunk.data(), std::streamsize(chunk.size())) || in.gcount() > 0)
      hash = fnv1a64(
          std::span(reinterpret_cast<const unsigned char*>(chunk.data()), std::size_t(in.gcount())),
          hash);
  }
  return {{"path", folder.string()}, {"fnv1a64", fnv1a64_hex(hash)}};
}

// The photos of a backgrounds directory: their names and one hash over names and bytes.
nlohmann::json backgrounds_identity(const fs::path& directory) {
  if (directory.empty()) return "none";
  std::string all;
  for (const fs::path& photo : sim::list_lab_photos(directory)) {
    std::ifstream in(photo, std::ios::binary);
    std::stringstream content;
    content << in.rdbuf();
    if (!in) throw Error("cannot read the photo").file(photo.string()).field("backgrounds");
    all += photo.filename().string() + '\0' + fnv1a64_hex(fnv1a64(content.str())) + '\n';
  }
  return {{"path", directory.string()}, {"fnv1a64", fnv1a64_hex(fnv1a64(all))}};
}

std::string describe(const std::string& key, const nlohmann::json& value) {
  if ((key == "scene" || key == "default_scene" || key == "backgrounds" || key == "objects") &&
      value.is_object())
    return value.value("path", "?") + " (hash " + value.value("fnv1a64", "?") + ")";
  if (key == "resolution" && value.is_array() && value.size() == 2)
    return value[0].dump() + "x" + value[1].dump();
  return value.is_string() ? value.get<std::string>() : value.dump();
}

bool same_input(const std::string& key, const nlohmann::json& existing,
                const nlohmann::json& wanted) {
  if ((key == "scene" || key == "default_scene" || key == "backgrounds" || key == "objects") &&
      existing.is_object() && wanted.is_object())
    return existing.value("fnv1a64", "") == wanted.value("fnv1a64", "");
  return existing == wanted;
}

}  // namespace

nlohmann::json dataset_identity(const GeneratorOptions& options, const DatasetPlan& plan) {
  const PlannedSequence& first = plan.sequences.front();
  return {{"format", kFormatVersion},
          {"generator_version", ICUB_TWIN_VERSION},
          {"preset", std::string(preset_name(options.preset))},
          {"seed", options.seed},
          {"frames", first.frames},
          {"resolution", {first.outputs.width, first.outputs.height}},
          {"scene", scene_identity(options.scene)},
          {"objects", objects_identity(options.objects)},
          // Without a scene file the sessions load the lab: its content is an input too.
          {"default_scene",
           options.scene.empty() ? scene_identity(sim::lab_scene_path()) : nlohmann::json("none")},
          {"backgrounds", backgrounds_identity(options.backgrounds)},
          {"png_compression", options.images.png_compression},
          {"jpeg_quality", options.images.jpeg_quality},
          {"categories", options.categories},
          {"instances", options.instances},
          {"sets", options.sets},
          {"cue", options.cue},
          {"masks", options.masks},
          {"depth", options.depth},
          {"sequences", plan.sequences.size()}};
}

std::optional<nlohmann::json> read_dataset_identity(const fs::path& directory) {
  const fs::path path = directory / "generator.json";
  std::ifstream in(path);
  if (!in) return std::nullopt;
  nlohmann::json identity;
  try {
    identity = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error("not JSON: " + describe_json_error(e)).file(path.string());
  }
  if (!identity.is_object()) throw Error("expected a JSON object").file(path.string());
  return identity;
}

std::optional<std::string> identity_difference(const nlohmann::json& existing,
                                               const nlohmann::json& wanted) {
  for (const char* key : kIdentityKeys) {
    if (!existing.contains(key) || !wanted.contains(key) ||
        same_input(key, existing[key], wanted[key]))
      continue;
    return std::string(key) + "=" + describe(key, existing[key]) + ", not " +
           describe(key, wanted[key]);
  }
  return std::nullopt;
}

bool identity_predates_file_lists(const nlohmann::json& identity) {
  return !identity.contains("format");
}

GeneratorOptions options_from_identity(const nlohmann::json& identity, const std::string& source) {
  GeneratorOptions options;
  try {
    options.preset = parse_preset(identity.at("preset").get<std::string>());
    options.seed = identity.at("seed").get<std::uint64_t>();
    options.frames = identity.at("frames").get<int>();
    const auto& resolution = identity.at("resolution");
    options.width = resolution.at(0).get<int>();
    options.height = resolution.at(1).get<int>();
    if (identity.contains("png_compression"))
      options.images.png_compression = identity.at("png_compression").get<int>();
    if (identity.contains("jpeg_quality"))
      options.images.jpeg_quality = identity.at("jpeg_quality").get<int>();
    if (identity.contains("categories"))
      options.categories = identity.at("categories").get<std::string>();
    if (identity.contains("instances")) options.instances = identity.at("instances").get<int>();
    if (identity.contains("sets")) options.sets = identity.at("sets").get<std::string>();
    if (identity.contains("cue")) options.cue = identity.at("cue").get<std::string>();
    if (identity.contains("masks")) options.masks = identity.at("masks").get<bool>();
    if (identity.contains("depth")) options.depth = identity.at("depth").get<bool>();
    if (identity.contains("objects") && identity.at("objects").is_object())
      options.objects = identity.at("objects").at("path").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw Error("generator.json: " + describe_json_error(e)).file(source);
  } catch (Error& e) {
    throw e.file(source);
  }
  return options;
}

}  // namespace icub::datasets
