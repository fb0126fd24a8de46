// The frame folders of the twin's hello-icubworld and categorization trees: <5 digits>.png frames
// numbered from 00000, their img_info.txt (stamps in seconds since the start of the sequence, a
// box or the no-box line, robot mode's square crop window), and the crops of those frames.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "release_check/bounded_lines.hpp"
#include "release_check/image_headers.hpp"
#include "release_check/release_context.hpp"

namespace icub::datasets::release_check {
namespace {

constexpr double kEpochStampSeconds = 1e9;  // 2001: a sequence's own clock never gets there
constexpr std::size_t kFrameDigits = 5;

std::string frame_name(std::size_t index) {
  char text[32];
  std::snprintf(text, sizeof text, "%05zu.png", index);
  return text;
}

bool is_png_frame(std::string_view name) {
  return is_numbered_name(name, kFrameDigits, ".png");
}
constexpr FrameNaming kPngFrames{is_png_frame, "5 digits and .png", "00042.png"};

// A PNG's header; nullopt (reported) when the file is not a whole PNG.
std::optional<PngProbe> read_png(Context& context, const fs::path& path) {
  const PngProbe probe = probe_png(path);
  if (!whole_image(context, path, probe, "png", "PNG")) return std::nullopt;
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

bool is_no_box_line(const ReleasedImgInfoLine& v) {
  return v.centroid_x == -1 && v.centroid_y == -1 && v.blob_pixels == 0 && v.top_left_x == -1 &&
         v.top_left_y == -1 && v.width == -1 && v.height == -1;
}

void check_box(Context& context, const PresetImages& images, const fs::path& file, int line,
               const ReleasedImgInfoLine& v, bool robot) {
  if (images.width > 0) check_box_inside(context, file, line, v, images.width, images.height);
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
        "the box " + box_text(v) + " is not square: robot-mode lines have the square crop window");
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
  std::optional<double> previous_time;
  check_img_info_lines(
      context, path, folder.frames, kPngFrames, [&](int n, const ReleasedImgInfoLine& v) {
        if (v.image_time < 0 || v.box_time < 0) {
          context.deviation(
              path, n, "img_info.time",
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
        check_box_time(context, path, n, v);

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
      });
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
  const std::optional<fs::path> info =
      sort_frame_entries(context, *entries, kPngFrames, "frames.name", [&](const Entry& entry) {
        frames.frames.insert(entry.name);
        check_frame_png(context, images, entry);
      });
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
