#include "datasets/dataset_layout.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"
#include "datasets/scheduler_shard.hpp"

namespace icub::datasets {
namespace {

void check_component(const std::string& value, const char* field) {
  if (value.empty() || value.find('/') != std::string::npos ||
      value.find('\\') != std::string::npos || value.front() == '.' ||
      value.find('\0') != std::string::npos)
    throw usage_error("'" + value + "' is not a usable folder name",
                      std::string("SequenceKey.") + field);
}

std::string numbered(int index, const std::string& extension) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%05d", index);
  return buffer + extension;
}

}  // namespace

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
  return numbered(index, frame_extension);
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
      const std::string day = "day" + std::to_string(key.day);
      const auto sequence = root / "Images" / key.category / key.instance / key.set / day;
      paths.frames_dir = sequence / "left";
      paths.right_frames_dir = sequence / "right";
      paths.crops_dir = root / "crops" / key.set / day / key.category;
      paths.crop_prefix = key.instance + "_";
      paths.frame_extension = ".jpg";
      break;
    }
  }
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
    const long cx = std::lround(b.x + 0.5 * b.width), cy = std::lround(b.y + 0.5 * b.height);
    std::snprintf(buffer, sizeof buffer, " %.6f %.6f %ld %ld %d %ld %ld %ld %ld", line.image_time,
                  line.box_time, cx, cy, line.blob_pixels, tlx, tly, w, h);
  } else {
    std::snprintf(buffer, sizeof buffer, " %.6f %.6f -1 -1 0 -1 -1 -1 -1", line.image_time,
                  line.box_time);
  }
  return line.name + buffer;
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
