// check_icubworld_release: which trees of the release DIR holds, each walked by its own rules.
#include "datasets/icubworld_release_check.hpp"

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

  std::vector<std::pair<int, rc::Entry>> parts, cropped;
  std::optional<rc::Entry> images, annotations, image_sets;
  for (const rc::Entry& entry : *entries) {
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
    return report;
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
  return report;
}

}  // namespace icub::datasets
