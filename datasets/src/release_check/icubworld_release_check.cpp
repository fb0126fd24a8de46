// check_icubworld_release: which format DIR is in (or is asked for), and which trees of it DIR
// holds, each walked by its own rules.
#include "datasets/icubworld_release_check.hpp"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "release_check/release_context.hpp"

namespace icub::datasets {
namespace {
namespace rc = release_check;

struct PartName {
  int part = 0;  // the K of partK, 0 when out of range
  bool cropped = false;
};

// "part3" / "part3_cropped"; nullopt for names that are not of that form.
std::optional<PartName> part_name(std::string_view name) {
  if (!name.starts_with("part")) return std::nullopt;
  PartName result;
  std::string_view rest = name.substr(4);
  if (rest.ends_with("_cropped")) {
    result.cropped = true;
    rest.remove_suffix(8);
  }
  if (rest.empty() || rest.size() > 3) return std::nullopt;
  for (char c : rest)
    if (c < '0' || c > '9') return std::nullopt;
  const int k = std::stoi(std::string(rest));
  result.part = k >= 1 && k <= 4 ? k : 0;
  return result;
}

// The iCWT trees among the root's entries; tree.not_icwt when there are none.
void check_icwt(rc::Context& context, const std::vector<rc::Entry>& entries,
                ReleaseCheckReport& report) {
  const std::filesystem::path& root = context.root();
  std::vector<std::pair<int, rc::Entry>> parts, cropped;
  std::optional<rc::Entry> images, annotations, image_sets;
  for (const rc::Entry& entry : entries) {
    if (!entry.directory) continue;
    if (const std::optional<PartName> name = part_name(entry.name)) {
      if (name->part == 0) {
        context.deviation(entry.path, 0, "tree.unknown_part",
                          "'" + entry.name + "': the release has part1 .. part4");
        continue;
      }
      (name->cropped ? cropped : parts).emplace_back(name->part, entry);
    } else if (entry.name == "Images") {
      images = entry;
    } else if (entry.name == "Annotations") {
      annotations = entry;
    } else if (entry.name == "ImageSets") {
      image_sets = entry;
    }
  }
  if (parts.empty() && cropped.empty() && !annotations) {
    context.deviation(root, 0, "tree.not_icwt",
                      "not an iCubWorld Transformations tree: no part1 .. part4, "
                      "part1_cropped .. part4_cropped or Annotations folder in it");
    return;
  }
  for (const auto& [part, entry] : parts) {
    report.top_folders.push_back(entry.name);
    ++report.counts.parts;
    rc::walk_tree(context, entry.path, rc::TreeKind::part, part,
                  [&](const rc::DayFolder& day) { rc::check_frame_day(context, day); });
  }
  for (const auto& [part, entry] : cropped) {
    report.top_folders.push_back(entry.name);
    ++report.counts.cropped_parts;
    rc::walk_tree(context, entry.path, rc::TreeKind::cropped, part,
                  [&](const rc::DayFolder& day) { rc::check_frame_day(context, day); });
  }
  if (images) {
    report.top_folders.push_back(images->name);
    rc::walk_tree(context, images->path, rc::TreeKind::images, 0,
                  [&](const rc::DayFolder& day) { rc::check_frame_day(context, day); });
  } else if (annotations || image_sets) {
    context.deviation(root / "Images", 0, "detection.no_images",
                      "no Images folder: the detection loaders read Images/<id>.jpg for each "
                      "annotation");
  }
  if (annotations) {
    report.top_folders.push_back(annotations->name);
    rc::walk_tree(context, annotations->path, rc::TreeKind::annotations, 0,
                  [&](const rc::DayFolder& day) {
                    rc::check_annotation_day(context, day, images.has_value());
                  });
  }
  if (image_sets) {
    report.top_folders.push_back(image_sets->name);
    rc::check_image_sets(context, image_sets->path, images.has_value());
  }
}

bool holds_icwt(const std::vector<rc::Entry>& entries) {
  return std::any_of(entries.begin(), entries.end(), [](const rc::Entry& entry) {
    return entry.directory && (part_name(entry.name) || entry.name == "Annotations");
  });
}

bool holds_folder(const std::vector<rc::Entry>& entries, std::string_view name) {
  return std::any_of(entries.begin(), entries.end(),
                     [&](const rc::Entry& entry) { return entry.directory && entry.name == name; });
}

// hello-icubworld or categorization: `format`, or (automatic) what generator.json or the tree
// says; automatic when it is neither (reported).
ReleaseFormat preset_format(rc::Context& context, ReleaseFormat format,
                            const rc::GeneratorFile& generator) {
  const auto named = [&]() -> std::optional<ReleaseFormat> {
    if (generator.preset == "hello-icubworld") return ReleaseFormat::hello_icubworld;
    if (generator.preset == "categorization") return ReleaseFormat::categorization;
    return std::nullopt;
  }();
  if (format == ReleaseFormat::automatic) {
    if (named) return *named;
    std::string looked_for;
    format = rc::preset_of_tree(context, looked_for);
    if (format == ReleaseFormat::automatic) {
      context.deviation(context.root(), 0, "tree.not_icubworld",
                        "not an iCubWorld tree: " + looked_for);
      return format;
    }
  }
  if (generator.present && !generator.preset.empty() && named != format) {
    std::string message = "names the preset '";
    message.append(generator.preset).append("', but the tree is checked as ");
    message.append(kReleaseFormatNames.name_of(format));
    context.deviation(context.root() / "generator.json", 0, "generator.preset", message);
  }
  return format;
}

}  // namespace

ReleaseCheckReport check_icubworld_release(const std::filesystem::path& root,
                                           const ReleaseCheckOptions& options) {
  std::error_code error;
  if (!std::filesystem::is_directory(root, error))
    throw Error("not a folder", Error::Kind::bad_usage).file(root.string());
  ReleaseCheckReport report;
  rc::Context context(root, options, report);
  const auto entries = context.list(root);
  if (!entries) return report;

  ReleaseFormat format = options.format;
  const bool frames = holds_folder(*entries, "frames"), crops = holds_folder(*entries, "crops");
  if (format == ReleaseFormat::automatic) {
    if (holds_icwt(*entries)) {
      format = ReleaseFormat::icwt;
    } else if (!frames && !crops) {
      context.deviation(root, 0, "tree.not_icubworld",
                        "not an iCubWorld tree: no part1 .. part4, part1_cropped .. "
                        "part4_cropped or Annotations folder (icwt) and no frames or crops "
                        "folder (hello-icubworld, categorization) in it");
      return report;
    }
  }
  if (format == ReleaseFormat::icwt) {
    report.format = format;
    check_icwt(context, *entries, report);
    return report;
  }
  const rc::GeneratorFile generator = rc::read_generator_file(context);
  report.format = preset_format(context, format, generator);
  if (report.format == ReleaseFormat::automatic) return report;
  if (frames) report.top_folders.emplace_back("frames");
  if (crops) report.top_folders.emplace_back("crops");
  rc::check_preset_tree(context, report.format, generator);
  return report;
}

}  // namespace icub::datasets
