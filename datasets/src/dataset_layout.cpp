#include "datasets/dataset_layout.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"
#include "datasets/scheduler_shard.hpp"

namespace icub::datasets {
namespace fs = std::filesystem;
namespace {

void check_component(const std::string& value, const char* field) {
  if (value.empty() || value.find('/') != std::string::npos ||
      value.find('\\') != std::string::npos || value.front() == '.' ||
      value.find('\0') != std::string::npos)
    throw usage_error("'" + value + "' is not a usable folder name",
                      std::string("SequenceKey.") + field);
}

std::string numbered(int index, const std::string& extension, int digits = 5) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%0*d", digits, index);
  return buffer + extension;
}

}  // namespace

int icwt_part_of(std::string_view category) {
  for (std::size_t i = 0; i < kIcwtCategories.size(); ++i)
    if (kIcwtCategories[i] == category) return int(i / 5) + 1;
  return 0;
}

std::string_view preset_name(DatasetPreset preset) {
  return kDatasetPresetNames.name_of(preset);
}

DatasetPreset parse_preset(std::string_view name) {
  try {
    return kDatasetPresetNames.parse(name);
  } catch (Error& e) {
    throw e.field("preset");
  }
}

std::string SequenceKey::id() const {
  check_component(category, "category");
  check_component(instance, "instance");
  switch (preset) {
    case DatasetPreset::hello_icubworld:
      check_component(split, "split");
      return to_string(mode) + "/" + split + "/" + instance;
    case DatasetPreset::categorization:
      check_component(set, "set");
      return set + "/" + category + "/" + instance;
    case DatasetPreset::transformations:
      check_component(set, "set");
      if (day < 0) throw usage_error("must be ≥ 0", "SequenceKey.day");
      return set + "/day" + std::to_string(day) + "/" + category + "/" + instance;
  }
  throw Error("unknown preset").field("SequenceKey.preset");
}

std::string SequencePaths::frame_name(int index) const {
  return numbered(first_frame_number + index, frame_extension, frame_digits);
}
std::string SequencePaths::crop_name(int index) const {
  return crop_prefix + numbered(index, ".png");
}

SequencePaths sequence_paths(const std::filesystem::path& root, const SequenceKey& key) {
  const std::string id = key.id();  // validates the components
  SequencePaths paths;
  paths.frame_extension = ".png";
  switch (key.preset) {
    case DatasetPreset::hello_icubworld:
      paths.frames_dir = root / "frames" / to_string(key.mode) / key.split / key.instance;
      paths.crops_dir = root / "crops" / to_string(key.mode) / key.split / key.instance;
      break;
    case DatasetPreset::categorization:
      paths.frames_dir = root / "frames" / key.set / key.category / key.instance;
      paths.crops_dir = root / "crops" / key.set / key.category;
      paths.crop_prefix = key.instance + "_";
      break;
    case DatasetPreset::transformations: {
      const int part = icwt_part_of(key.category);
      if (part == 0)
        throw usage_error("'" + key.category + "' is not an iCubWorld Transformations category",
                          "SequenceKey.category");
      const std::string day = "day" + std::to_string(key.day);
      const fs::path object = fs::path(key.category) / key.instance / key.set / day;
      const std::string part_name = "part" + std::to_string(part);
      paths.day_dir = root / part_name / object;
      paths.frames_dir = paths.day_dir / "left";
      paths.right_frames_dir = paths.day_dir / "right";
      paths.cropped_dir = root / (part_name + "_cropped") / object / "left";
      paths.right_cropped_dir = root / (part_name + "_cropped") / object / "right";
      paths.annotations_dir = root / "Annotations" / object / "left";
      paths.detection_images_dir = root / "Images" / object / "left";
      paths.crops_dir = root / "crops" / key.set / day / key.category;
      paths.crop_prefix = key.instance + "_";
      paths.frame_extension = ".jpg";
      paths.first_frame_number = key.first_frame_number;
      paths.frame_digits = 8;
      break;
    }
  }
  paths.masks_dir = root / "masks" / id;
  paths.depth_dir = root / "depth" / id;
  paths.manifest = root / "sequences" / (id + ".jsonl");
  paths.manifest_partial = root / "sequences" / (id + ".jsonl.partial");
  return paths;
}

ShardSpec ShardSpec::parse(std::string_view text) {
  const auto bad = [&](const std::string& why) {
    return usage_error("bad shard '" + std::string(text) + "': " + why, "shard");
  };
  const auto slash = text.find('/');
  if (text.substr(0, slash) == "auto") {
    std::optional<int> count;
    if (slash != std::string_view::npos) {
      const std::string_view n = text.substr(slash + 1);
      int value = 0;
      const auto [end, error] = std::from_chars(n.data(), n.data() + n.size(), value);
      if (n.empty() || error != std::errc() || end != n.data() + n.size() || value < 1)
        throw bad("N is not a positive integer; expected auto or auto/N");
      count = value;
    }
    return shard_from_scheduler(count, process_environment());
  }
  if (slash == std::string_view::npos) throw bad("expected I/N, e.g. 0/4, or auto");
  auto number = [&](std::string_view part, const char* what) {
    int value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size() ||
        part[0] == '-' || part[0] == '+')
      throw bad(std::string(what) + " is not a non-negative integer; expected I/N, e.g. 0/4");
    return value;
  };
  ShardSpec spec;
  spec.index = number(text.substr(0, slash), "I");
  spec.count = number(text.substr(slash + 1), "N");
  if (spec.count < 1) throw bad("N must be ≥ 1");
  if (spec.index >= spec.count) throw bad("I must be < N (shards are numbered from 0)");
  return spec;
}

std::vector<std::size_t> shard_positions(std::size_t n, const ShardSpec& shard) {
  std::vector<std::size_t> positions;
  for (std::size_t p = std::size_t(shard.index); p < n; p += std::size_t(shard.count))
    positions.push_back(p);
  return positions;
}

std::string format_img_info_line(const ImgInfoLine& line) {
  if (line.name.empty() || line.name.find_first_of(" \t\n") != std::string::npos)
    throw Error("img_info.txt names must be non-empty without spaces").field("ImgInfoLine.name");
  char buffer[256];
  if (line.box) {
    const perception::ImageBox& b = *line.box;
    const long tlx = std::lround(b.x), tly = std::lround(b.y);
    const long w = std::lround(b.width), h = std::lround(b.height);
    const cv::Point2d c = line.centre.value_or(b.centre());
    const long cx = std::lround(c.x), cy = std::lround(c.y);
    std::snprintf(buffer, sizeof buffer, " %.6f %.6f %ld %ld %d %ld %ld %ld %ld", line.image_time,
                  line.box_time, cx, cy, line.blob_pixels, tlx, tly, w, h);
  } else {
    std::snprintf(buffer, sizeof buffer, " %.6f %.6f -1 -1 0 -1 -1 -1 -1", line.image_time,
                  line.box_time);
  }
  return line.name + buffer;
}

std::string format_img_info_lr_line(const ImgInfoLine& right, const ImgInfoLine& left) {
  if (!right.box || !left.box)
    throw Error("img_info_LR.txt pairs frames with a box only").field("ImgInfoLine.box");
  const std::string right_line = format_img_info_line(right);
  // The right eye's part stops after its centroid: name img_t bb_t cx cy.
  std::size_t end = 0;
  for (int field = 0; field < 5; ++field) end = right_line.find(' ', end + 1);
  return right_line.substr(0, end) + " " + format_img_info_line(left);
}

ImgInfoLine parse_img_info_line(std::string_view text) {
  std::istringstream in{std::string(text)};
  ImgInfoLine line;
  long cx, cy, tlx, tly, w, h;
  in >> line.name >> line.image_time >> line.box_time >> cx >> cy >> line.blob_pixels >> tlx >>
      tly >> w >> h;
  std::string rest;
  if (!in || (in >> rest))
    throw Error("malformed img_info.txt line '" + std::string(text) +
                "' (expected: name img_t bb_t cx cy blobPixels tlx tly w h)");
  if (w >= 0 && h >= 0)
    line.box = perception::ImageBox{double(tlx), double(tly), double(w), double(h)};
  return line;
}

}  // namespace icub::datasets
