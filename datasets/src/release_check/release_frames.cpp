// The day folders of partK, partK_cropped and Images: frames, img_info.txt, img_info_LR.txt.
#include <cmath>
#include <map>
#include <set>

#include "release_check/bounded_lines.hpp"
#include "release_check/image_headers.hpp"
#include "release_check/release_context.hpp"
#include "release_check/release_lines.hpp"

namespace icub::datasets::release_check {
namespace {

// Stamps are printed with 6 decimals: the same stamp read twice differs by binary rounding only.
constexpr double kSameStampSeconds = 1.2e-6;
constexpr double kMaxPairGapSeconds = 0.05;    // the left and right frames of one pair
constexpr double kEarliestStampSeconds = 1e9;  // 2001: anything smaller is not an epoch stamp

bool is_jpeg_frame(std::string_view name) {
  return is_frame_name(name, ".jpg");
}
constexpr FrameNaming kJpegFrames{is_jpeg_frame, "8 digits and .jpg", "00005481.jpg"};

struct EyeFolder {
  bool listed = false;                        // the folder exists and could be listed
  std::set<std::string> frames;               // its frame names
  std::map<std::string, double> image_times;  // img_t by name, from its img_info.txt
};

void check_frame_file(Context& context, const Entry& frame, TreeKind kind) {
  ++context.counts().frames;
  const JpegProbe probe = probe_jpeg(frame.path);
  if (!whole_image(context, frame.path, probe, "jpeg", "JPEG")) return;
  const std::string size = size_text(probe.width, probe.height, probe.components);
  if (kind == TreeKind::cropped) {
    if (probe.width > kCropSide || probe.height > kCropSide || probe.components != 3)
      context.deviation(frame.path, 0, "cropped.size",
                        size +
                            ": crops are at most 256×256 with 3 channels (the loaders pad "
                            "smaller ones)");
  } else if (probe.width != kImageWidth || probe.height != kImageHeight || probe.components != 3) {
    context.deviation(frame.path, 0, "jpeg.size", size + ", not 640×480 with 3 channels");
  }
}

void check_box(Context& context, const fs::path& file, int line, const ReleasedImgInfoLine& v) {
  if (v.width < 0 || v.height < 0 || v.centroid_x == -1 || v.centroid_y == -1) {
    context.deviation(file, line, "img_info.no_box",
                      "a line without a box (bb_cx -1 or a negative size): a released frame "
                      "is written only when a blob was found");
    return;
  }
  if (v.blob_pixels < -1)
    context.deviation(file, line, "img_info.blob_pixels",
                      "bbpxN " + std::to_string(v.blob_pixels) +
                          " is negative (only -1, written in robot mode, is allowed)");
  check_box_inside(context, file, line, v, kImageWidth, kImageHeight);
  std::string odd;
  const auto even = [&](const char* name, int value) {
    if (value % 2 != 0)
      odd += (odd.empty() ? "" : ", ") + std::string(name) + " " + std::to_string(value);
  };
  even("bb_cx", v.centroid_x);
  even("bb_cy", v.centroid_y);
  even("bb_tlx", v.top_left_x);
  even("bb_tly", v.top_left_y);
  even("bb_w", v.width);
  even("bb_h", v.height);
  if (!odd.empty()) odd += " odd";
  if (v.blob_pixels >= 0 && v.blob_pixels % 4 != 0)
    odd += (odd.empty() ? "" : "; ") + std::string("bbpxN ") + std::to_string(v.blob_pixels) +
           " not a multiple of 4";
  if (!odd.empty())
    context.deviation(file, line, "img_info.odd",
                      odd + ": the tracker ran at 320×240 and its values were doubled");
}

void check_img_info(Context& context, const fs::path& path, EyeFolder& eye) {
  std::optional<double> previous_time;
  check_img_info_lines(
      context, path, eye.frames, kJpegFrames, [&](int n, const ReleasedImgInfoLine& v) {
        if (!(v.image_time > kEarliestStampSeconds)) {
          context.deviation(
              path, n, "img_info.time",
              "img_t " + seconds(v.image_time) + " is not a time stamp in seconds since the epoch");
        } else {
          if (previous_time && v.image_time <= *previous_time)
            context.deviation(path, n, "img_info.time_order",
                              "img_t " + seconds(v.image_time) +
                                  " is not after the line before's " + seconds(*previous_time));
          previous_time = v.image_time;
        }
        check_box_time(context, path, n, v);
        check_box(context, path, n, v);
        eye.image_times.emplace(v.name, v.image_time);
      });
}

// The frame names of partK's folder matching a crop folder; none if it cannot be listed.
std::optional<std::set<std::string>> full_frames(Context& context, const fs::path& folder) {
  if (!context.is_folder_inside(folder)) return std::nullopt;
  std::set<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (names.size() == kMaxEntries) return std::nullopt;
    const std::string name = it->path().filename().string();
    if (is_jpeg_frame(name)) names.insert(name);
  }
  if (error) return std::nullopt;
  return names;
}

EyeFolder check_eye(Context& context, const fs::path& path, const DayFolder& day) {
  EyeFolder eye;
  const auto entries = context.list(path);
  if (!entries) return eye;
  eye.listed = true;
  ++context.counts().frame_folders;
  const std::optional<fs::path> info =
      sort_frame_entries(context, *entries, kJpegFrames, "frame.name", [&](const Entry& entry) {
        eye.frames.insert(entry.name);
        check_frame_file(context, entry, day.kind);
      });
  const std::size_t n = eye.frames.size();
  if (context.options().check_frame_count && (n < 100 || n > 499))
    context.deviation(path, 0, "frame.count",
                      std::to_string(n) +
                          " frames: a released folder holds 100..499 (the public loaders "
                          "assert it)");
  if (day.kind == TreeKind::part) {
    if (info)
      check_img_info(context, *info, eye);
    else
      context.deviation(path / "img_info.txt", 0, "img_info.missing",
                        "missing: every eye folder of a part has one, a line per frame");
  }
  if (day.kind == TreeKind::cropped) {
    const fs::path full = day.full_counterpart() / path.filename();
    if (const auto names = full_frames(context, full)) {
      for (const std::string& frame : eye.frames)
        if (!names->contains(frame))
          context.deviation(path / frame, 0, "cropped.not_in_full",
                            "a crop of no frame of " + context.relative(full));
    }
  }
  return eye;
}

void check_lr_side(Context& context, const fs::path& path, int n, const char* side,
                   const std::string& name, double image_time, const EyeFolder& eye) {
  const std::string field = std::string("img") + side;
  const std::string folder = side[0] == 'R' ? "right" : "left";
  if (!eye.listed) return;
  if (!eye.frames.contains(name)) {
    context.deviation(path, n, "lr.no_frame",
                      field + "_name " + name + " is not a frame of " + folder + "/");
    return;
  }
  const auto stamp = eye.image_times.find(name);
  if (stamp != eye.image_times.end() && std::abs(stamp->second - image_time) > kSameStampSeconds)
    context.deviation(path, n, "lr.time_mismatch",
                      field + "_t " + seconds(image_time) + " of " + name + " is not its img_t " +
                          seconds(stamp->second) + " in " + folder + "/img_info.txt");
}

void check_lr(Context& context, const fs::path& path, const EyeFolder& left,
              const EyeFolder& right) {
  std::optional<std::ifstream> in = open_text(context, path);
  if (!in) return;
  BoundedLineReader reader(*in, kReleaseMaxLineBytes);
  std::string text;
  while (next_line(context, path, reader, text, kMaxInfoLines, "lr.too_many_lines")) {
    const int n = reader.number();
    ImgInfoLrLine v;
    if (const auto problem = read_img_info_lr_fields(text, v)) {
      if (problem->field == "fields")
        context.deviation(path, n, "lr.field_count",
                          problem->message +
                              " (imgR_name imgR_t bbR_t bbR_cx bbR_cy imgL_name "
                              "imgL_t bbL_t bbL_cx bbL_cy bbL_pxN bbL_tlx bbL_tly "
                              "bbL_w bbL_h)");
      else
        context.deviation(path, n, "lr.field", problem->field + ": " + problem->message);
      continue;
    }
    check_lr_side(context, path, n, "R", v.right_name, v.right_image_time, right);
    check_lr_side(context, path, n, "L", v.left.name, v.left.image_time, left);
    const double gap = std::abs(v.right_image_time - v.left.image_time);
    if (gap > kMaxPairGapSeconds)
      context.deviation(
          path, n, "lr.pair_time",
          "imgR_t and imgL_t are " + seconds(gap) + " s apart (a pair is at most 0.05 s apart)");
  }
}

}  // namespace

void check_frame_day(Context& context, const DayFolder& day) {
  const auto entries = context.list(day.path);
  if (!entries) return;
  EyeFolder left, right;
  bool has_left = false, has_right = false;
  std::optional<fs::path> lr;
  for (const Entry& entry : *entries) {
    if (entry.directory && entry.name == "left") {
      has_left = true;
      left = check_eye(context, entry.path, day);
    } else if (entry.directory && entry.name == "right") {
      has_right = true;
      right = check_eye(context, entry.path, day);
    } else if (entry.name == "img_info_LR.txt" && entry.regular) {
      lr = entry.path;
    } else {
      context.deviation(entry.path, 0, "tree.unexpected_entry",
                        std::string(entry.directory ? "a folder" : "a file") +
                            " where left/, right/ and img_info_LR.txt are expected");
    }
  }
  if (day.kind != TreeKind::part) {
    if (!has_left && !has_right)
      context.deviation(day.path, 0, "eye.missing", "neither a left nor a right folder");
    return;  // crops and detection images come without stereo pairing
  }
  if (!has_left) context.deviation(day.path / "left", 0, "eye.missing", "no left folder");
  if (!has_right) context.deviation(day.path / "right", 0, "eye.missing", "no right folder");
  if (lr)
    check_lr(context, *lr, left, right);
  else
    context.deviation(day.path / "img_info_LR.txt", 0, "lr.missing",
                      "missing: every day folder of a part pairs its left and right frames");
}

}  // namespace icub::datasets::release_check
