// `icub-twin dataset check DIR`: whether a folder is an iCubWorld tree that the loaders written
// for the real sets read unchanged. Three formats (ReleaseCheckOptions::format; by default the one
// the tree holds):
//
// iCubWorld Transformations (iCWT) as the real set was released; the rules are listed in
// docs/datasets.md#the-released-icubworld-transformations-format; in short:
//
//   DIR/partK/<category>/<category><N>/<SET>/day<D>/{left,right}/<8 digits>.jpg   (K = 1..4)
//       each eye folder with img_info.txt, each day folder with img_info_LR.txt
//   DIR/partK_cropped/<same>/*.jpg              crops of at most 256×256, names ⊆ partK's
//   DIR/Images/<category>/<category><N>/<SET>/day<D>/<eye>/<8 digits>.jpg   detection images
//   DIR/Annotations/<same>/<8 digits>.xml       Pascal-VOC box of one object per image
//   DIR/ImageSets/**/*.txt                      frame ids "<category>/.../<eye>/<8 digits>"
//
// The twin's trees of iCubWorld 1.0 (hello-icubworld) and iCubWorld Categorization, with the
// released crop sides and img_info.txt lines (docs/datasets.md#the-other-presets-trees):
//
//   DIR/frames/{human,robot}/{train,test}/<object>/<5 digits>.png + img_info.txt
//   DIR/crops/{human,robot}/{train,test}/<object>/<5 digits>.png  (a crop per frame with a box)
//   DIR/frames/<set>/<category>/<category><N>/<5 digits>.png + img_info.txt
//   DIR/crops/<set>/<category>/<category><N>_<5 digits>.png
//       set: train, demonstrator, categorization, robot, background
//
// Checking only reads: nothing under DIR is written, symbolic links that lead outside DIR are
// not followed, lines longer than kReleaseMaxLineBytes and oversized files are deviations, and
// the memory used is bounded by one folder's listings. Every deviation names its file (relative
// to DIR), its line when it is one, and a stable rule id:
//
//   ReleaseCheckOptions options;
//   options.check_frame_count = false;           // a short test set
//   const ReleaseCheckReport report = check_icubworld_release("iCWT", options);
//   for (const ReleaseDeviation& d : report.deviations) ... d.path, d.line, d.rule, d.message
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/enum_names.hpp"

namespace icub::datasets {

// Longer lines are a deviation of their own (rule "line.too_long"), never read whole.
inline constexpr std::size_t kReleaseMaxLineBytes = 4096;

// The formats checked: automatic is the one the tree holds (partK/, partK_cropped/ or
// Annotations/: icwt; else frames/ or crops/: the preset that generator.json names, or that the
// folders under frames/ are of).
enum class ReleaseFormat { automatic, icwt, hello_icubworld, categorization };
inline constexpr auto kReleaseFormatNames =
    enum_names<ReleaseFormat>("format", {{ReleaseFormat::automatic, "auto"},
                                         {ReleaseFormat::icwt, "icwt"},
                                         {ReleaseFormat::hello_icubworld, "hello-icubworld"},
                                         {ReleaseFormat::categorization, "categorization"}});

struct ReleaseCheckOptions {
  ReleaseFormat format = ReleaseFormat::automatic;
  // iCWT: a frame folder holds 100..499 frames (the public loaders assert it); off for short
  // sets. The other formats have no such range.
  bool check_frame_count = true;
  // Deviations kept in ReleaseCheckReport::deviations; all are counted.
  std::size_t max_reported = 1000;
};

struct ReleaseDeviation {
  std::string path;  // relative to the checked folder, '/'-separated; "." for the folder itself
  int line = 0;      // 1-based line of `path`, 0 when the deviation is not of one line
  std::string rule;  // stable id, e.g. "img_info.field_count" (docs/datasets.md lists them)
  std::string message;
};

struct ReleaseCheckCounts {
  std::size_t parts = 0;          // partK folders
  std::size_t cropped_parts = 0;  // partK_cropped folders
  std::size_t objects = 0;        // iCWT: <category><N> folders, over every tree; else the
                                  // distinct objects (<category>/<category><N> in categorization)
  std::size_t frame_folders = 0;  // eye folders; else frames/.../<object> folders
  std::size_t frames = 0;         // .jpg (.png) frames whose header was read
  std::size_t lines = 0;          // lines of img_info.txt, img_info_LR.txt and ImageSets lists
  std::size_t annotations = 0;    // Annotations XML files
  std::size_t image_set_ids = 0;  // ids listed in ImageSets
  std::size_t crops{};            // hello-icubworld, categorization: crops/ PNGs read
};

struct ReleaseCheckReport {
  // The format checked; automatic when DIR is none of them (rule "tree.not_icubworld").
  ReleaseFormat format = ReleaseFormat::automatic;
  std::vector<std::string> top_folders;  // what DIR holds of the release: "part3", "frames", ...
  std::vector<ReleaseDeviation> deviations;            // the first options.max_reported
  std::size_t deviation_count = 0;                     // all of them
  std::map<std::string, std::size_t> count_by_rule{};  // rule id → deviations
  ReleaseCheckCounts counts{};
  bool ok() const { return deviation_count == 0; }
};

// Throws icub::Error (bad usage) when `root` is not a folder; everything found inside it is a
// deviation in the report, unreadable files and folders included.
ReleaseCheckReport check_icubworld_release(const std::filesystem::path& root,
                                           const ReleaseCheckOptions& options = {});

// One line of an eye folder's img_info.txt, read as `%s %f %f %d %d %d %d %d %d %d`:
//   name img_t bb_t bb_cx bb_cy bbpxN bb_tlx bb_tly bb_w bb_h
struct ReleasedImgInfoLine {
  std::string name;         // the frame's file name, e.g. "00005481.jpg"
  double image_time = 0.0;  // img_t: the image's stamp, seconds since the epoch
  double box_time = 0.0;    // bb_t: the blob message's own stamp
  int centroid_x = 0;       // bb_cx
  int centroid_y = 0;       // bb_cy
  int blob_pixels = 0;      // bbpxN (-1 in robot mode)
  int top_left_x = 0;       // bb_tlx
  int top_left_y = 0;       // bb_tly
  int width = 0;            // bb_w
  int height = 0;           // bb_h
};

// One line of a day folder's img_info_LR.txt (15 fields): a right frame and the left frame
// paired with it, `%s %f %f %d %d %s %f %f %d %d %d %d %d %d %d`:
//   imgR_name imgR_t bbR_t bbR_cx bbR_cy  imgL_name imgL_t bbL_t bbL_cx bbL_cy bbL_pxN bbL_tlx
//   bbL_tly bbL_w bbL_h
struct ImgInfoLrLine {
  std::string right_name;
  double right_image_time = 0.0;
  double right_box_time = 0.0;
  int right_centroid_x = 0;
  int right_centroid_y = 0;
  ReleasedImgInfoLine left{};  // the left frame's fields, as in its img_info.txt line
};

// Both throw icub::Error whose field() names the offending field ("bb_w", "imgL_t") or
// "fields" when the line does not have exactly 10 (15) whitespace-separated fields.
ReleasedImgInfoLine parse_released_img_info_line(std::string_view text);
ImgInfoLrLine parse_img_info_lr_line(std::string_view text);

}  // namespace icub::datasets
