// The frame folders of the twin's hello-icubworld and categorization trees: <5 digits>.png frames
// numbered from 00000, their img_info.txt (stamps in seconds since the start of the sequence, a
// box or the no-box line, robot mode's square crop window), and the crops of those frames.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "release_check/bounded_lines.hpp"
#include "release_check/image_headers.hpp"
#include "release_check/release_context.hpp"
#include "release_check/release_lines.hpp"

namespace icub::datasets::release_check {
namespace {

constexpr double kMaxBoxDelaySeconds = 0.5;
constexpr double kEpochStampSeconds = 1e9;  // 2001: a sequence's own clock never gets there
constexpr std::size_t kFrameDigits = 5;

std::string seconds(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f", value);
  return text;
}

std::string frame_name(std::size_t index) {
  char text[32];
  std::snprintf(text, sizeof text, "%05zu.png", index);
  return text;
}

bool is_png_frame(std::string_view name) {
  return is_numbered_name(name, kFrameDigits, ".png");
}

std::string size_text(int width, int height, int channels) {
  return std::to_string(width) + "×" + std::to_string(height) + " with " +
         std::to_string(channels) + " channels";
}

// A PNG's header; nullopt (reported) when the file is not a whole PNG.
std::optional<PngProbe> read_png(Context& context, const fs::path& path) {
  const PngProbe probe = probe_png(path);
  switch (probe.result) {
    case PngProbe::Result::unreadable:
      context.deviation(path, 0, "file.unreadable", "cannot read it: " + probe.detail);
      return std::nullopt;
    case PngProbe::Result::not_png:
      context.deviation(path, 0, "png.not_png", "not a PNG: " + probe.detail);
      return std::nullopt;
    case PngProbe::Result::malformed:
      context.deviation(path, 0, "png.malformed", "a broken PNG: " + probe.detail);
      return std::nullopt;
    case PngProbe::Result::truncated:
      context.deviation(path, 0, "png.truncated", "a truncated PNG: " + probe.detail);
      return std::nullopt;
    case PngProbe::Result::ok:
      break;
  }
  return probe;
}

void check_frame_png(Context& context, PresetImages& images, const Entry& frame) {
  ++context.counts().frames;
  const std::optional<PngProbe> probe = read_png(context, frame.path);
  if (!probe) return;
  if (images.width == 0) {
    images.width = probe->width;
    images.height = probe->height;
    images.size_source = "the size of " + context.relative(frame.path);
  }
  if (probe->width != images.width || probe->height != images.height || probe->channels != 3)
    context.deviation(frame.path, 0, "png.size",
                      size_text(probe->width, probe->height, probe->channels) + ", not " +
                          size_text(images.width, images.height, 3) + " (" + images.size_source +
                          ")");
}

const char* line_fields = "name img_t bb_t bb_cx bb_cy bbpxN bb_tlx bb_tly bb_w bb_h";

bool is_no_box_line(const ReleasedImgInfoLine& v) {
  return v.centroid_x == -1 && v.centroid_y == -1 && v.blob_pixels == 0 && v.top_left_x == -1 &&
         v.top_left_y == -1 && v.width == -1 && v.height == -1;
}

void check_box(Context& context, const PresetImages& images, const fs::path& file, int line,
               const ReleasedImgInfoLine& v, bool robot) {
  const std::string box = "(tlx " + std::to_string(v.top_left_x) + ", tly " +
                          std::to_string(v.top_left_y) + ", w " + std::to_string(v.width) + ", h " +
                          std::to_string(v.height) + ")";
  if (images.width > 0) {
    const std::string image =
        std::to_string(images.width) + "×" + std::to_string(images.height) + " image";
    const long long right = static_cast<long long>(v.top_left_x) + v.width;
    const long long bottom = static_cast<long long>(v.top_left_y) + v.height;
    if (v.top_left_x < 0 || v.top_left_y < 0 || v.width <= 0 || v.height <= 0 ||
        right > images.width || bottom > images.height)
      context.deviation(file, line, "img_info.box_outside",
                        "the box " + box + " is not a non-empty box inside the " + image);
    if (v.centroid_x < 0 || v.centroid_x >= images.width || v.centroid_y < 0 ||
        v.centroid_y >= images.height)
      context.deviation(file, line, "img_info.centroid_outside",
                        "the centroid (" + std::to_string(v.centroid_x) + ", " +
                            std::to_string(v.centroid_y) + ") is outside the " + image);
  }
  if (!robot) {
    if (v.blob_pixels < 0)
      context.deviation(file, line, "img_info.blob_pixels",
                        "bbpxN " + std::to_string(v.blob_pixels) +
                            " is negative: a human-mode box has its blob's pixel count");
    return;
  }
  // Robot mode: the real module tracks the hand (no blob: bbpxN -1) and writes the square it
  // crops around it.
  if (v.blob_pixels != -1)
    context.deviation(file, line, "img_info.robot_box",
                      "bbpxN " + std::to_string(v.blob_pixels) +
                          ": robot-mode lines have -1 (the hand is tracked, not a blob)");
  if (v.width != v.height) {
    context.deviation(
        file, line, "img_info.robot_box",
        "the box " + box + " is not square: robot-mode lines have the square crop window");
  } else if (images.width > 0) {
    const auto [low, high] = images.crop_sides(true);
    if (v.width < low || v.width > high)
      context.deviation(file, line, "img_info.robot_box",
                        "the square's side " + std::to_string(v.width) +
                            " is not the robot crop side " + std::to_string(low) +
                            (high != low ? " or " + std::to_string(high) : std::string()) + " (" +
                            images.crop_rule(true) + ")");
  }
}

void check_img_info(Context& context, const PresetImages& images, const fs::path& path,
                    PresetFrames& folder, bool robot) {
  std::optional<std::ifstream> in = open_text(context, path);
  if (!in) return;
  BoundedLineReader reader(*in, kReleaseMaxLineBytes);
  std::string text;
  std::set<std::string> seen;
  std::optional<std::string> previous_name;
  std::optional<double> previous_time;
  while (next_line(context, path, reader, text, kMaxInfoLines, "img_info.too_many_lines")) {
    const int n = reader.number();
    ReleasedImgInfoLine v;
    if (const auto problem = read_img_info_fields(text, v)) {
      if (problem->field == "fields")
        context.deviation(path, n, "img_info.field_count",
                          problem->message + " (" + line_fields + ")");
      else
        context.deviation(path, n, "img_info.field", problem->field + ": " + problem->message);
      if (problem->field != "fields" && is_png_frame(v.name)) seen.insert(v.name);
      continue;
    }
    if (!is_png_frame(v.name)) {
      context.deviation(path, n, "img_info.name",
                        "'" + v.name + "' is not a frame name (5 digits and .png)");
      continue;
    }
    if (!folder.frames.contains(v.name))
      context.deviation(path, n, "img_info.no_frame", v.name + " is not in the folder");
    if (seen.contains(v.name)) {
      context.deviation(path, n, "img_info.duplicate", "a second line for " + v.name);
    } else if (previous_name && v.name <= *previous_name) {
      context.deviation(path, n, "img_info.order",
                        v.name + " after " + *previous_name + ": names increase line by line");
    }
    seen.insert(v.name);
    previous_name = v.name;

    if (v.image_time < 0 || v.box_time < 0) {
      context.deviation(path, n, "img_info.time",
                        "img_t " + seconds(v.image_time) + ", bb_t " + seconds(v.box_time) +
                            ": stamps are seconds since the start of the sequence, not negative");
    } else if (v.image_time >= kEpochStampSeconds) {
      context.deviation(path, n, "img_info.time",
                        "img_t " + seconds(v.image_time) +
                            " is an epoch stamp: stamps are seconds since the start of the "
                            "sequence");
    } else {
      if (previous_time && v.image_time < *previous_time)
        context.deviation(path, n, "img_info.time_order",
                          "img_t " + seconds(v.image_time) + " is before the line before's " +
                              seconds(*previous_time));
      previous_time = v.image_time;
    }
    const double delay = std::abs(v.image_time - v.box_time);
    if (delay > kMaxBoxDelaySeconds)
      context.deviation(path, n, "img_info.box_time",
                        "bb_t " + seconds(v.box_time) + " is " + seconds(delay) +
                            " s from img_t (more than 0.5 s)");

    if (is_no_box_line(v)) {
      folder.unboxed.insert(v.name);
    } else if (v.width < 0 || v.height < 0) {
      context.deviation(path, n, "img_info.no_box",
                        "a negative box size: a line without a box reads "
                        "-1 -1 0 -1 -1 -1 -1 after its stamps");
    } else {
      folder.boxed.insert(v.name);
      check_box(context, images, path, n, v, robot);
    }
  }
  for (const std::string& frame : folder.frames)
    if (!seen.contains(frame))
      context.deviation(path.parent_path() / frame, 0, "img_info.missing_line",
                        "no line for it in img_info.txt");
}

}  // namespace

std::pair<int, int> PresetImages::crop_sides(bool robot) const {
  const int base = categorization ? (robot ? 320 : 160) : (robot ? 160 : 80);
  const double exact = double(base) * width / (categorization ? 640.0 : 320.0);
  const auto fit = [&](double side) {
    return std::min(height, std::max(categorization ? 8 : 1, int(side)));
  };
  return {fit(std::floor(exact)), fit(std::ceil(exact))};
}

std::string PresetImages::crop_rule(bool robot) const {
  if (categorization)
    return robot ? "320·W/640 in the robot set" : "160·W/640 in the human-mode sets";
  return robot ? "160·W/320 in robot mode" : "80·W/320 in human mode";
}

PresetFrames check_preset_frames(Context& context, PresetImages& images, const fs::path& folder,
                                 bool robot) {
  PresetFrames frames;
  const auto entries = context.list(folder);
  if (!entries) return frames;
  frames.listed = true;
  ++context.counts().frame_folders;
  std::optional<fs::path> info;
  for (const Entry& entry : *entries) {
    if (entry.name == "img_info.txt" && entry.regular) {
      info = entry.path;
    } else if (!entry.regular) {
      context.deviation(
          entry.path, 0, "tree.unexpected_entry",
          std::string(entry.directory ? "a folder" : "a special file") + " in a frame folder");
    } else if (!is_png_frame(entry.name)) {
      context.deviation(
          entry.path, 0, "frames.name",
          "'" + entry.name + "' is not a frame name (5 digits and .png, e.g. 00042.png)");
    } else {
      frames.frames.insert(entry.name);
      check_frame_png(context, images, entry);
    }
  }
  if (frames.frames.empty()) {
    context.deviation(folder, 0, "frames.missing", "no frames (<5 digits>.png) in it");
  } else {
    // Equal widths: the names sort as their numbers do.
    std::size_t index = 0;
    for (const std::string& name : frames.frames) {
      if (name != frame_name(index)) {
        context.deviation(folder / frame_name(index), 0, "frames.numbering",
                          "missing, with " + name +
                              " in the folder: frames are numbered from 00000 without gaps");
        break;
      }
      ++index;
    }
  }
  if (info)
    check_img_info(context, images, *info, frames, robot);
  else
    context.deviation(folder / "img_info.txt", 0, "img_info.missing",
                      "missing: every frame folder has one, a line per frame");
  return frames;
}

void check_preset_crops(Context& context, const PresetImages& images, const PresetFrames& frames,
                        const fs::path& frames_folder, const std::vector<PresetCrop>& crops,
                        const std::function<fs::path(const std::string&)>& crop_path, bool robot) {
  std::set<std::string> cropped;
  const std::string frames_name = context.relative(frames_folder);
  for (const PresetCrop& crop : crops) {
    ++context.counts().crops;
    cropped.insert(crop.frame);
    if (const std::optional<PngProbe> probe = read_png(context, crop.entry.path);
        probe && images.width > 0) {
      const auto [low, high] = images.crop_sides(robot);
      if (probe->width != probe->height || probe->width < low || probe->width > high ||
          probe->channels != 3)
        context.deviation(crop.entry.path, 0, "crop.size",
                          size_text(probe->width, probe->height, probe->channels) +
                              ", not a square of side " + std::to_string(low) +
                              (high != low ? " or " + std::to_string(high) : std::string()) +
                              " with 3 channels (" + images.crop_rule(robot) + " for the " +
                              std::to_string(images.width) + "-wide frames)");
    }
    if (!frames.listed) continue;
    if (!frames.frames.contains(crop.frame))
      context.deviation(crop.entry.path, 0, "crop.no_frame",
                        "a crop of no frame of " + frames_name + " (no " + crop.frame + ")");
    else if (frames.unboxed.contains(crop.frame))
      context.deviation(crop.entry.path, 0, "crop.no_box",
                        "a crop of " + crop.frame + ", whose img_info.txt line has no box");
  }
  for (const std::string& frame : frames.boxed)
    if (frames.frames.contains(frame) && !cropped.contains(frame))
      context.deviation(
          crop_path(frame), 0, "crop.missing",
          "no crop of " + frames_name + "/" + frame + ", whose img_info.txt line has a box");
}

}  // namespace icub::datasets::release_check
