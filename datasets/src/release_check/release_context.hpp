// What the checks of a released iCubWorld Transformations tree share: the release's fixed names
// (the part table, the sets, the day pairs), the report that deviations go to, a folder listing
// that stays inside the checked folder, and the walk over <category>/<object>/<SET>/day<D>; and
// what the checks of the twin's hello-icubworld and categorization trees share.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "datasets/icubworld_release_check.hpp"
#include "release_check/bounded_lines.hpp"

namespace icub::datasets::release_check {
namespace fs = std::filesystem;

inline constexpr int kImageWidth = 640;
inline constexpr int kImageHeight = 480;
inline constexpr int kCropSide = 256;
// Far above any real folder (< 500 frames), low enough that one folder's names fit in memory.
inline constexpr std::size_t kMaxEntries = 100000;
inline constexpr int kMaxInfoLines = 100000;
inline constexpr std::uintmax_t kMaxXmlBytes = 64 * 1024;

int part_of_category(std::string_view category);  // 1..4 in the released table, 0 if absent
std::string_view categories_of_part(int part);    // "book, cellphone, ..." for messages
bool is_set_name(std::string_view name);
std::optional<int> day_number(std::string_view name);  // "day3" → 3; days 1..8 only
bool is_object_name(std::string_view object, std::string_view category);  // "mug1".."mug10"
bool is_eye_name(std::string_view name);                                  // "left", "right"

struct Entry {
  std::string name;
  fs::path path;
  bool directory = false;
  bool regular = false;
};

class Context {
 public:
  Context(const fs::path& root, const ReleaseCheckOptions& options, ReleaseCheckReport& report);

  void deviation(const fs::path& path, int line, std::string_view rule, std::string message);
  std::string relative(const fs::path& path) const;

  // The folder's entries by name; links that lead outside the root (or nowhere) are reported and
  // left out. nullopt, reported, when the folder cannot be listed or is implausibly large.
  std::optional<std::vector<Entry>> list(const fs::path& folder);
  // A regular file (after links) inside the root.
  bool is_file_inside(const fs::path& path) const;
  bool is_folder_inside(const fs::path& path) const;

  const fs::path& root() const { return root_; }
  const ReleaseCheckOptions& options() const { return options_; }
  ReleaseCheckCounts& counts() { return report_.counts; }

 private:
  bool inside(const fs::path& canonical) const;
  bool followable(const Entry& link);  // a link to something inside the root (else reported)

  fs::path root_;
  fs::path canonical_root_;
  const ReleaseCheckOptions& options_;
  ReleaseCheckReport& report_;
};

// Opens an untrusted text file; a failure is reported naming it.
std::optional<std::ifstream> open_text(Context& context, const fs::path& path);
// The next line to check, false at the end; too long lines and more than `max_lines` lines are
// reported. Counts the lines read.
bool next_line(Context& context, const fs::path& path, BoundedLineReader& reader, std::string& line,
               int max_lines, std::string_view too_many_rule);

// What the frame folders of the release (release_frames.cpp) and of the presets
// (preset_frames.cpp) share.

std::string seconds(double value);                           // "12.500000"
std::string size_text(int width, int height, int channels);  // "640×480 with 3 channels"
std::string box_text(const ReleasedImgInfoLine& line);       // "(tlx 1, tly 2, w 3, h 4)"

// Whether a frame's header probe (image_headers.hpp) found a whole image; if not, it is reported
// as file.unreadable, or as `rule`.not_`rule`, .malformed or .truncated ("jpeg", "JPEG").
template <class Probe>
bool whole_image(Context& context, const fs::path& path, const Probe& probe, std::string_view rule,
                 std::string_view format) {
  using Result = typename Probe::Result;
  const std::string prefix(rule), name(format);
  if (probe.result == Result::ok) return true;
  if (probe.result == Result::unreadable)
    context.deviation(path, 0, "file.unreadable", "cannot read it: " + probe.detail);
  else if (probe.result == Result::malformed)
    context.deviation(path, 0, prefix + ".malformed", "a broken " + name + ": " + probe.detail);
  else if (probe.result == Result::truncated)
    context.deviation(path, 0, prefix + ".truncated", "a truncated " + name + ": " + probe.detail);
  else  // the one result left: not_jpeg, not_png
    context.deviation(path, 0, prefix + ".not_" + prefix, "not a " + name + ": " + probe.detail);
  return false;
}

// How a tree names its frames, for the checks and their messages.
struct FrameNaming {
  bool (*is_frame)(std::string_view name);
  std::string_view description;  // "8 digits and .jpg"
  std::string_view example;      // "00005481.jpg"
};

// Goes through a frame folder's entries: hands each frame to `frame` and returns the folder's
// img_info.txt when it has one; a file not named as a frame is reported as `name_rule`, and
// anything else as tree.unexpected_entry.
std::optional<fs::path> sort_frame_entries(Context& context, const std::vector<Entry>& entries,
                                           const FrameNaming& naming, std::string_view name_rule,
                                           const std::function<void(const Entry&)>& frame);

// Reads the img_info.txt of a folder holding `frames`: reports the lines that do not parse, the
// names that are not frames, not in the folder, repeated or out of order, and the frames without
// a line; hands every other line to `check` with its number.
void check_img_info_lines(Context& context, const fs::path& path,
                          const std::set<std::string>& frames, const FrameNaming& naming,
                          const std::function<void(int, const ReleasedImgInfoLine&)>& check);
// bb_t at most 0.5 s from img_t.
void check_box_time(Context& context, const fs::path& path, int line, const ReleasedImgInfoLine& v);
// The line's box non-empty and inside a width×height image, and its centroid too.
void check_box_inside(Context& context, const fs::path& path, int line,
                      const ReleasedImgInfoLine& v, int width, int height);

// The trees of the release, which differ in what their day folders hold.
enum class TreeKind { part, cropped, images, annotations };

struct DayFolder {
  fs::path path;
  TreeKind kind = TreeKind::part;
  int part = 0;          // K of partK / partK_cropped, 0 for Images and Annotations
  std::string category;  // "mug"
  std::string object;    // "mug1"
  std::string set;       // "ROT2D"
  std::string day;       // "day3"
  // The same folder in partK: the frames a crop folder's names must come from.
  fs::path full_counterpart() const;
};

// Checks `top`/<category>/<object>/<SET>/day<D> and hands every day folder to `visit`.
void walk_tree(Context& context, const fs::path& top, TreeKind kind, int part,
               const std::function<void(const DayFolder&)>& visit);

// The day folders' contents (release_frames.cpp, release_detection.cpp).
void check_frame_day(Context& context, const DayFolder& day);
void check_annotation_day(Context& context, const DayFolder& day, bool images_present);
void check_image_sets(Context& context, const fs::path& top, bool images_present);

// The twin's hello-icubworld and categorization trees (preset_tree.cpp, preset_frames.cpp).

// What generator.json at the root says, when it is there and readable.
struct GeneratorFile {
  bool present = false;
  std::string preset;             // "" when it names none
  int width = 0, height = 0;      // its resolution; 0 when it has none
  std::vector<std::string> sets;  // the sets it generated ("sets"); empty: the preset's all
};
GeneratorFile read_generator_file(Context& context);

// The preset the root's frames/ (or crops/) folder holds, or ReleaseFormat::automatic (and what
// was looked for in `looked_for`) when it is neither.
ReleaseFormat preset_of_tree(Context& context, std::string& looked_for);
// Walks frames/ and crops/ as `format` (hello_icubworld or categorization) lays them out.
void check_preset_tree(Context& context, ReleaseFormat format, const GeneratorFile& generator);

// The frame size of the tree being checked and its crop sides.
struct PresetImages {
  bool categorization = false;
  int width = 0, height = 0;  // 0 until known
  std::string size_source;    // "generator.json's resolution", or the first frame's path
  // The crop sides allowed in a mode: base·W/reference rounded either way, at most the height.
  std::pair<int, int> crop_sides(bool robot) const;
  std::string crop_rule(bool robot) const;  // "80·W/320 (human mode)" for messages
};

// What the crops of a frame folder are checked against.
struct PresetFrames {
  bool listed = false;            // the folder could be listed
  std::set<std::string> frames;   // its frame names
  std::set<std::string> boxed;    // frames whose img_info.txt line has a box
  std::set<std::string> unboxed;  // frames whose line is the no-box line
};
// Checks a frame folder: its PNGs, their numbering and its img_info.txt (robot: robot mode).
PresetFrames check_preset_frames(Context& context, PresetImages& images, const fs::path& folder,
                                 bool robot);

struct PresetCrop {
  Entry entry;
  std::string frame;  // the name of the frame it is a crop of, "00042.png"
};
// Checks the crops of one frame folder, and that every frame with a box has one (`crop_path`:
// where a frame's crop would be).
void check_preset_crops(Context& context, const PresetImages& images, const PresetFrames& frames,
                        const fs::path& frames_folder, const std::vector<PresetCrop>& crops,
                        const std::function<fs::path(const std::string&)>& crop_path, bool robot);

}  // namespace icub::datasets::release_check
