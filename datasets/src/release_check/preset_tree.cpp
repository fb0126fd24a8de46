// The twin's hello-icubworld and categorization trees: generator.json's preset and resolution,
// which preset a tree holds, and the walk over frames/ and crops/ (mode/split/object folders,
// set/category/instance folders) that hands each frame folder and its crops to preset_frames.cpp.
#include <algorithm>
#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/option_values.hpp"
#include "release_check/release_context.hpp"

namespace icub::datasets::release_check {
namespace {

constexpr std::uintmax_t kMaxGeneratorBytes = 64 * 1024;
constexpr int kMaxResolution = 100000;
constexpr std::array<std::string_view, 2> kModes{"human", "robot"};
constexpr std::array<std::string_view, 2> kSplits{"train", "test"};
constexpr std::array<std::string_view, 5> kSets{"train", "demonstrator", "categorization", "robot",
                                                "background"};

template <std::size_t N>
bool one_of(std::string_view name, const std::array<std::string_view, N>& names) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

template <std::size_t N>
std::string listed(const std::array<std::string_view, N>& names) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) text += i + 1 == N ? " or " : ", ";
    text += names[i];
  }
  return text;
}

// "a, b, c" of at most five names, then how many more.
std::string some_names(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < 5; ++i) text += (i > 0 ? ", " : "") + names[i];
  if (names.size() > 5) text += " and " + std::to_string(names.size() - 5) + " more";
  return text;
}

void unexpected(Context& context, const Entry& entry, std::string_view expected) {
  std::string message = entry.directory ? "a folder" : "a file";
  message.append(" where ").append(expected).append(" are expected");
  context.deviation(entry.path, 0, "tree.unexpected_entry", message);
}

// The sub-folders of `folder` named one of `names`, by name; files (tree.unexpected_entry) and
// other folders (`rule`) are reported, and so are missing names when `all` are required (those
// of `only` when it names some: the sets generator.json says were generated).
template <std::size_t N>
std::vector<Entry> named_folders(Context& context, const fs::path& folder,
                                 const std::array<std::string_view, N>& names,
                                 std::string_view rule, std::string_view what, bool all,
                                 const std::vector<std::string>& only = {}) {
  std::vector<Entry> found;
  const auto entries = context.list(folder);
  if (!entries) return found;
  for (const Entry& entry : *entries) {
    if (!entry.directory) {
      unexpected(context, entry, std::string(what) + " folders");
    } else if (!one_of(entry.name, names)) {
      std::string message = "'" + entry.name + "' is no ";
      message.append(what).append(" (").append(listed(names)).append(")");
      context.deviation(entry.path, 0, rule, message);
    } else {
      found.push_back(entry);
    }
  }
  if (all)
    for (std::string_view name : names) {
      if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
      if (std::none_of(found.begin(), found.end(),
                       [&](const Entry& entry) { return entry.name == name; })) {
        const std::string message = only.empty()
                                        ? "missing: the tree has a folder for every " +
                                              std::string(what) + " (" + listed(names) + ")"
                                        : "missing: generator.json's \"sets\" names it";
        context.deviation(folder / name, 0, rule, message);
      }
    }
  // In the order of `names`: train before test.
  std::sort(found.begin(), found.end(), [&](const Entry& a, const Entry& b) {
    return std::find(names.begin(), names.end(), a.name) <
           std::find(names.begin(), names.end(), b.name);
  });
  return found;
}

// The sub-folders of `folder`; files reported.
std::vector<Entry> sub_folders(Context& context, const fs::path& folder, std::string_view what) {
  std::vector<Entry> found;
  const auto entries = context.list(folder);
  if (!entries) return found;
  for (const Entry& entry : *entries) {
    if (entry.directory)
      found.push_back(entry);
    else
      unexpected(context, entry, what);
  }
  return found;
}

// Names of the folders under `folder` (inside the root), without reporting: for telling presets.
std::set<std::string> folder_names(const Context& context, const fs::path& folder) {
  std::set<std::string> names;
  if (!context.is_folder_inside(folder)) return names;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (names.size() == kMaxEntries) break;
    if (context.is_folder_inside(it->path())) names.insert(it->path().filename().string());
  }
  return names;
}

// "mug1" of "mug": the category and a number from 1, without leading zeros.
bool is_instance_name(std::string_view instance, std::string_view category) {
  if (!instance.starts_with(category)) return false;
  const std::string_view number = instance.substr(category.size());
  if (number.empty() || number.size() > 6 || number[0] == '0') return false;
  return std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The crops of one folder: `<prefix><5 digits>.png` files (others reported as crop.name) by the
// frame they are of; folders in it are unexpected.
std::vector<PresetCrop> crops_in(Context& context, const std::vector<Entry>& entries) {
  std::vector<PresetCrop> crops;
  for (const Entry& entry : entries) {
    if (!entry.regular) {
      context.deviation(
          entry.path, 0, "tree.unexpected_entry",
          std::string(entry.directory ? "a folder" : "a special file") + " in a crop folder");
    } else if (!is_numbered_name(entry.name, 5, ".png")) {
      context.deviation(entry.path, 0, "crop.name",
                        "'" + entry.name + "' is not a crop name (5 digits and .png)");
    } else {
      crops.push_back({entry, entry.name});
    }
  }
  return crops;
}

// Every folder of `folders` lacking some of the objects (categories) the others have.
void check_same_names(Context& context, const std::map<fs::path, std::set<std::string>>& folders,
                      std::string_view rule, std::string_view what) {
  std::set<std::string> all;
  for (const auto& [folder, names] : folders) all.insert(names.begin(), names.end());
  for (const auto& [folder, names] : folders) {
    std::vector<std::string> missing;
    std::set_difference(all.begin(), all.end(), names.begin(), names.end(),
                        std::back_inserter(missing));
    if (missing.empty()) continue;
    std::string message = "no folder for ";
    message.append(some_names(missing))
        .append(", which other folders of frames/ have: every one holds the same ")
        .append(what);
    context.deviation(folder, 0, rule, message);
  }
}

class PresetWalk {
 public:
  PresetWalk(Context& context, ReleaseFormat format, const GeneratorFile& generator)
      : context_(context),
        frames_(context.root() / "frames"),
        crops_(context.root() / "crops"),
        has_frames_(context.is_folder_inside(frames_)),
        has_crops_(context.is_folder_inside(crops_)) {
    images_.categorization = format == ReleaseFormat::categorization;
    sets_ = generator.sets;
    if (generator.width > 0) {
      images_.width = generator.width;
      images_.height = generator.height;
      images_.size_source = "generator.json's resolution";
    }
  }

  void run() {
    if (!has_frames_) context_.deviation(frames_, 0, "frames.missing", "no frames/ folder");
    if (!has_crops_) context_.deviation(crops_, 0, "crop.missing", "no crops/ folder");
    if (images_.categorization)
      walk_categorization();
    else
      walk_hello();
    context_.counts().objects = objects_.size();
  }

 private:
  void walk_hello() {
    std::map<fs::path, std::set<std::string>> objects_by_folder;
    if (has_frames_) {
      for (const Entry& mode : named_folders(context_, frames_, kModes, "tree.mode", "mode", true))
        for (const Entry& split :
             named_folders(context_, mode.path, kSplits, "tree.split", "split", true)) {
          std::set<std::string>& objects = objects_by_folder[split.path];
          for (const Entry& object : sub_folders(context_, split.path, "object folders")) {
            objects.insert(object.name);
            objects_.insert(object.name);
            const bool robot = mode.name == "robot";
            const PresetFrames frames = check_preset_frames(context_, images_, object.path, robot);
            if (!has_crops_) continue;
            const fs::path crop_folder = crops_ / mode.name / split.name / object.name;
            std::vector<PresetCrop> crops;
            if (context_.is_folder_inside(crop_folder))
              if (const auto entries = context_.list(crop_folder))
                crops = crops_in(context_, *entries);
            check_preset_crops(
                context_, images_, frames, object.path, crops,
                [&](const std::string& frame) { return crop_folder / frame; }, robot);
          }
        }
      check_same_names(context_, objects_by_folder, "objects.mismatch", "objects");
    }
    if (!has_crops_) return;
    // The crop folders whose frames are not there (the others were checked with their frames).
    for (const Entry& mode : named_folders(context_, crops_, kModes, "tree.mode", "mode", false))
      for (const Entry& split :
           named_folders(context_, mode.path, kSplits, "tree.split", "split", false))
        for (const Entry& object : sub_folders(context_, split.path, "object folders"))
          if (!context_.is_folder_inside(frames_ / mode.name / split.name / object.name))
            no_frames(object.path, frames_ / mode.name / split.name / object.name);
  }

  void walk_categorization() {
    std::map<fs::path, std::set<std::string>> categories_by_set;
    if (has_frames_) {
      for (const Entry& set :
           named_folders(context_, frames_, kSets, "tree.set", "set", true, sets_)) {
        std::set<std::string>& categories = categories_by_set[set.path];
        for (const Entry& category : sub_folders(context_, set.path, "category folders")) {
          categories.insert(category.name);
          walk_category(set, category);
        }
      }
      check_same_names(context_, categories_by_set, "categories.mismatch", "categories");
    }
    if (!has_crops_) return;
    for (const Entry& set : named_folders(context_, crops_, kSets, "tree.set", "set", false))
      for (const Entry& category : sub_folders(context_, set.path, "category folders"))
        if (!context_.is_folder_inside(frames_ / set.name / category.name))
          no_frames(category.path, frames_ / set.name / category.name);
  }

  void walk_category(const Entry& set, const Entry& category) {
    const bool robot = set.name == "robot";
    std::map<std::string, std::pair<fs::path, PresetFrames>> instances;
    for (const Entry& instance : sub_folders(context_, category.path, "instance folders")) {
      if (!is_instance_name(instance.name, category.name))
        context_.deviation(instance.path, 0, "object.name",
                           "'" + instance.name + "' is not " + category.name +
                               "<N> (the category and a number from 1, e.g. " + category.name +
                               "1)");
      objects_.insert(category.name + "/" + instance.name);
      instances.emplace(
          instance.name,
          std::pair(instance.path, check_preset_frames(context_, images_, instance.path, robot)));
    }
    if (!has_crops_) return;
    const fs::path crop_folder = crops_ / set.name / category.name;
    std::map<std::string, std::vector<PresetCrop>> crops;
    if (context_.is_folder_inside(crop_folder))
      if (const auto entries = context_.list(crop_folder))
        for (const Entry& entry : *entries) {
          const std::size_t underscore = entry.name.rfind('_');
          if (!entry.regular) {
            context_.deviation(
                entry.path, 0, "tree.unexpected_entry",
                std::string(entry.directory ? "a folder" : "a special file") + " in a crop folder");
          } else if (underscore == std::string::npos ||
                     !is_numbered_name(entry.name.substr(underscore + 1), 5, ".png")) {
            context_.deviation(
                entry.path, 0, "crop.name",
                "'" + entry.name + "' is not a crop name (<instance>_<5 digits>.png)");
          } else if (const std::string instance = entry.name.substr(0, underscore);
                     !instances.contains(instance)) {
            context_.deviation(entry.path, 0, "crop.no_frame",
                               "a crop of " + instance + ", which has no folder " +
                                   context_.relative(category.path / instance));
          } else {
            crops[instance].push_back({entry, entry.name.substr(underscore + 1)});
          }
        }
    for (const auto& [name, folder] : instances) {
      const std::string& instance = name;  // a structured binding cannot be captured (clang 14)
      check_preset_crops(
          context_, images_, folder.second, folder.first, crops[instance],
          [&](const std::string& frame) { return crop_folder / (instance + "_" + frame); }, robot);
    }
  }

  void no_frames(const fs::path& crops, const fs::path& frames) {
    context_.deviation(crops, 0, "crop.no_frame",
                       "crops of no frames: there is no " + context_.relative(frames));
  }

  Context& context_;
  PresetImages images_;
  fs::path frames_, crops_;
  bool has_frames_ = false, has_crops_ = false;
  std::vector<std::string> sets_;  // the categorization sets required; empty: all five
  std::set<std::string> objects_;
};

}  // namespace

GeneratorFile read_generator_file(Context& context) {
  GeneratorFile file;
  const fs::path path = context.root() / "generator.json";
  if (!context.is_file_inside(path)) return file;
  file.present = true;
  std::error_code error;
  const std::uintmax_t bytes = fs::file_size(path, error);
  if (error) {
    context.deviation(path, 0, "file.unreadable", "cannot read it: " + error.message());
    return file;
  }
  if (bytes > kMaxGeneratorBytes) {
    context.deviation(path, 0, "file.too_large",
                      std::to_string(bytes) + " bytes: the generator's record is well under " +
                          std::to_string(kMaxGeneratorBytes));
    return file;
  }
  std::optional<std::ifstream> in = open_text(context, path);
  if (!in) return file;
  std::stringstream text;
  text << in->rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  if (json.is_discarded() || !json.is_object()) {
    context.deviation(path, 0, "generator.malformed", "not a JSON object");
    return file;
  }
  if (const auto preset = json.find("preset"); preset != json.end()) {
    if (preset->is_string())
      file.preset = preset->get<std::string>();
    else
      context.deviation(path, 0, "generator.malformed", "\"preset\" is not a string");
  }
  if (const auto sets = json.find("sets"); sets != json.end()) {
    if (!sets->is_string()) {
      context.deviation(path, 0, "generator.malformed",
                        "\"sets\" is not a string (comma-separated set names)");
    } else {
      // Names outside the preset's sets are not required here; the tree walk reports such folders.
      const std::string list = sets->get<std::string>();
      if (!list.empty()) file.sets = option_values::split_comma_list(list);
    }
  }
  if (const auto resolution = json.find("resolution"); resolution != json.end()) {
    const auto side = [](const nlohmann::json& value) {
      return value.is_number_integer() && value.get<long long>() > 0 &&
             value.get<long long>() <= kMaxResolution;
    };
    if (resolution->is_array() && resolution->size() == 2 && side((*resolution)[0]) &&
        side((*resolution)[1])) {
      file.width = (*resolution)[0].get<int>();
      file.height = (*resolution)[1].get<int>();
    } else {
      context.deviation(path, 0, "generator.malformed",
                        "\"resolution\" is not [width, height] in pixels (the frames' size is "
                        "taken from the first frame)");
    }
  }
  return file;
}

ReleaseFormat preset_of_tree(Context& context, std::string& looked_for) {
  const bool frames = context.is_folder_inside(context.root() / "frames");
  const fs::path top = context.root() / (frames ? "frames" : "crops");
  const std::set<std::string> names = folder_names(context, top);
  const auto any = [&](std::initializer_list<const char*> wanted) {
    return std::any_of(wanted.begin(), wanted.end(),
                       [&](const char* name) { return names.contains(name); });
  };
  if (any({"human"})) return ReleaseFormat::hello_icubworld;
  if (any({"train", "demonstrator", "categorization", "background"}))
    return ReleaseFormat::categorization;
  if (any({"robot"})) {  // a mode of one, a set of the other: what is under it tells
    const std::set<std::string> below = folder_names(context, top / "robot");
    return below.contains("train") || below.contains("test") ? ReleaseFormat::hello_icubworld
                                                             : ReleaseFormat::categorization;
  }
  looked_for = std::string(frames ? "frames/" : "crops/") +
               " holds neither human/ and robot/ (hello-icubworld) nor train/, demonstrator/, "
               "categorization/, robot/ and background/ (categorization)";
  return ReleaseFormat::automatic;
}

void check_preset_tree(Context& context, ReleaseFormat format, const GeneratorFile& generator) {
  PresetWalk(context, format, generator).run();
}

}  // namespace icub::datasets::release_check
