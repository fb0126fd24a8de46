#include "release_check/release_context.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "datasets/dataset_layout.hpp"
#include "release_check/release_lines.hpp"

namespace icub::datasets::release_check {
namespace {

std::string day_list(const std::vector<int>& days) {
  std::string text;
  for (int day : days) text += (text.empty() ? "day" : ", day") + std::to_string(day);
  return text;
}

std::string pair_name(int pair) {
  return "{day" + std::to_string(2 * pair - 1) + ", day" + std::to_string(2 * pair) + "}";
}

}  // namespace

int part_of_category(std::string_view category) {
  return icwt_part_of(category);
}

std::string_view categories_of_part(int part) {
  static const std::array<std::string, 4> lists = [] {
    std::array<std::string, 4> text;
    for (const std::string_view category : kIcwtCategories) {
      std::string& list = text[std::size_t(icwt_part_of(category) - 1)];
      list += (list.empty() ? "" : ", ") + std::string(category);
    }
    return text;
  }();
  return part >= 1 && part <= 4 ? std::string_view(lists[std::size_t(part - 1)])
                                : std::string_view();
}

bool is_set_name(std::string_view name) {
  return name == "ROT2D" || name == "ROT3D" || name == "SCALE" || name == "TRANSL" || name == "MIX";
}

std::optional<int> day_number(std::string_view name) {
  if (name.size() != 4 || !name.starts_with("day") || name[3] < '1' || name[3] > '8')
    return std::nullopt;
  return name[3] - '0';
}

bool is_object_name(std::string_view object, std::string_view category) {
  if (!object.starts_with(category)) return false;
  const std::string_view number = object.substr(category.size());
  return number == "10" || (number.size() == 1 && number[0] >= '1' && number[0] <= '9');
}

bool is_eye_name(std::string_view name) {
  return name == "left" || name == "right";
}

fs::path DayFolder::full_counterpart() const {
  // path = <root>/partK_cropped/<category>/<object>/<set>/<day>
  return path.parent_path().parent_path().parent_path().parent_path().parent_path() /
         ("part" + std::to_string(part)) / category / object / set / day;
}

Context::Context(const fs::path& root, const ReleaseCheckOptions& options,
                 ReleaseCheckReport& report)
    : root_(root), canonical_root_(fs::canonical(root)), options_(options), report_(report) {}

void Context::deviation(const fs::path& path, int line, std::string_view rule,
                        std::string message) {
  ++report_.deviation_count;
  ++report_.count_by_rule[std::string(rule)];
  if (report_.deviations.size() < options_.max_reported)
    report_.deviations.push_back({relative(path), line, std::string(rule), std::move(message)});
}

std::string Context::relative(const fs::path& path) const {
  const std::string text = path.lexically_relative(root_).generic_string();
  if (text.empty() || text == ".") return ".";
  return text;
}

bool Context::inside(const fs::path& canonical) const {
  const auto [root_end, path_end] = std::mismatch(canonical_root_.begin(), canonical_root_.end(),
                                                  canonical.begin(), canonical.end());
  (void)path_end;
  return root_end == canonical_root_.end();
}

std::optional<std::vector<Entry>> Context::list(const fs::path& folder) {
  std::error_code error;
  fs::directory_iterator it(folder, error);
  if (error) {
    deviation(folder, 0, "tree.unreadable", "cannot list the folder: " + error.message());
    return std::nullopt;
  }
  std::vector<Entry> entries;
  while (it != fs::directory_iterator()) {
    if (entries.size() == kMaxEntries) {
      deviation(folder, 0, "tree.too_many_entries",
                "more than " + std::to_string(kMaxEntries) +
                    " entries (a released folder holds at most a few hundred): not checked");
      return std::nullopt;
    }
    Entry entry{it->path().filename().string(), it->path()};
    std::error_code entry_error;
    if (it->is_symlink(entry_error) && !followable(entry)) {
      it.increment(error);
      if (error) break;
      continue;
    }
    const fs::file_status status = fs::status(entry.path, entry_error);
    entry.directory = fs::is_directory(status);
    entry.regular = fs::is_regular_file(status);
    entries.push_back(std::move(entry));
    it.increment(error);
    if (error) break;
  }
  if (error) {
    deviation(folder, 0, "tree.unreadable", "cannot list the folder: " + error.message());
    return std::nullopt;
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.name < b.name; });
  return entries;
}

bool Context::followable(const Entry& link) {
  std::error_code error;
  const fs::path target = fs::canonical(link.path, error);
  if (error) {
    deviation(link.path, 0, "tree.unreadable",
              "a symbolic link that leads nowhere: " + error.message());
    return false;
  }
  if (!inside(target)) {
    deviation(
        link.path, 0, "tree.symlink_outside",
        "a symbolic link to " + target.string() + ", outside the checked folder: not followed");
    return false;
  }
  return true;
}

bool Context::is_file_inside(const fs::path& path) const {
  std::error_code error;
  const fs::path target = fs::canonical(path, error);
  return !error && inside(target) && fs::is_regular_file(target, error);
}

bool Context::is_folder_inside(const fs::path& path) const {
  std::error_code error;
  const fs::path target = fs::canonical(path, error);
  return !error && inside(target) && fs::is_directory(target, error);
}

// Opens an untrusted text file; a failure is reported naming it.
std::optional<std::ifstream> open_text(Context& context, const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    context.deviation(path, 0, "file.unreadable",
                      std::string("cannot read it: ") + std::strerror(errno));
    return std::nullopt;
  }
  return in;
}

// The next line to check, or false at the end (too long lines reported).
bool next_line(Context& context, const fs::path& path, BoundedLineReader& reader, std::string& line,
               int max_lines, std::string_view too_many_rule) {
  for (;;) {
    const BoundedLineReader::Status status = reader.next(line);
    if (status == BoundedLineReader::Status::end) return false;
    if (reader.number() > max_lines) {
      context.deviation(path, reader.number(), too_many_rule,
                        "more than " + std::to_string(max_lines) + " lines: the rest is not read");
      return false;
    }
    ++context.counts().lines;
    if (status == BoundedLineReader::Status::line) return true;
    context.deviation(path, reader.number(), "line.too_long",
                      "longer than " + std::to_string(kReleaseMaxLineBytes) + " bytes");
  }
}

std::string seconds(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f", value);
  return text;
}

std::string size_text(int width, int height, int channels) {
  return std::to_string(width) + "×" + std::to_string(height) + " with " +
         std::to_string(channels) + " channels";
}

std::string box_text(const ReleasedImgInfoLine& v) {
  return "(tlx " + std::to_string(v.top_left_x) + ", tly " + std::to_string(v.top_left_y) + ", w " +
         std::to_string(v.width) + ", h " + std::to_string(v.height) + ")";
}

std::optional<fs::path> sort_frame_entries(Context& context, const std::vector<Entry>& entries,
                                           const FrameNaming& naming, std::string_view name_rule,
                                           const std::function<void(const Entry&)>& frame) {
  std::optional<fs::path> info;
  for (const Entry& entry : entries) {
    if (entry.name == "img_info.txt" && entry.regular) {
      info = entry.path;
    } else if (!entry.regular) {
      context.deviation(
          entry.path, 0, "tree.unexpected_entry",
          std::string(entry.directory ? "a folder" : "a special file") + " in a frame folder");
    } else if (!naming.is_frame(entry.name)) {
      context.deviation(entry.path, 0, name_rule,
                        "'" + entry.name + "' is not a frame name (" +
                            std::string(naming.description) + ", e.g. " +
                            std::string(naming.example) + ")");
    } else {
      frame(entry);
    }
  }
  return info;
}

void check_img_info_lines(Context& context, const fs::path& path,
                          const std::set<std::string>& frames, const FrameNaming& naming,
                          const std::function<void(int, const ReleasedImgInfoLine&)>& check) {
  std::optional<std::ifstream> in = open_text(context, path);
  if (!in) return;
  BoundedLineReader reader(*in, kReleaseMaxLineBytes);
  std::string text;
  std::set<std::string> seen;
  std::optional<std::string> previous_name;
  while (next_line(context, path, reader, text, kMaxInfoLines, "img_info.too_many_lines")) {
    const int n = reader.number();
    ReleasedImgInfoLine v;
    if (const auto problem = read_img_info_fields(text, v)) {
      if (problem->field == "fields")
        context.deviation(
            path, n, "img_info.field_count",
            problem->message + " (name img_t bb_t bb_cx bb_cy bbpxN bb_tlx bb_tly bb_w bb_h)");
      else
        context.deviation(path, n, "img_info.field", problem->field + ": " + problem->message);
      // The line is there, only broken: its frame is not also without a line.
      if (problem->field != "fields" && naming.is_frame(v.name)) seen.insert(v.name);
      continue;
    }
    if (!naming.is_frame(v.name)) {
      context.deviation(
          path, n, "img_info.name",
          "'" + v.name + "' is not a frame name (" + std::string(naming.description) + ")");
      continue;
    }
    if (!frames.contains(v.name))
      context.deviation(path, n, "img_info.no_frame", v.name + " is not in the folder");
    if (seen.contains(v.name)) {
      context.deviation(path, n, "img_info.duplicate", "a second line for " + v.name);
    } else if (previous_name && v.name <= *previous_name) {
      context.deviation(path, n, "img_info.order",
                        v.name + " after " + *previous_name + ": names increase line by line");
    }
    seen.insert(v.name);
    previous_name = v.name;
    check(n, v);
  }
  for (const std::string& frame : frames)
    if (!seen.contains(frame))
      context.deviation(path.parent_path() / frame, 0, "img_info.missing_line",
                        "no line for it in img_info.txt");
}

void check_box_time(Context& context, const fs::path& path, int line,
                    const ReleasedImgInfoLine& v) {
  constexpr double kMaxBoxDelaySeconds = 0.5;  // the blob is matched to the image within this
  const double delay = std::abs(v.image_time - v.box_time);
  if (delay > kMaxBoxDelaySeconds)
    context.deviation(path, line, "img_info.box_time",
                      "bb_t " + seconds(v.box_time) + " is " + seconds(delay) +
                          " s from img_t (more than 0.5 s)");
}

void check_box_inside(Context& context, const fs::path& path, int line,
                      const ReleasedImgInfoLine& v, int width, int height) {
  const std::string image = std::to_string(width) + "×" + std::to_string(height) + " image";
  const long long right = static_cast<long long>(v.top_left_x) + v.width;
  const long long bottom = static_cast<long long>(v.top_left_y) + v.height;
  if (v.top_left_x < 0 || v.top_left_y < 0 || v.width <= 0 || v.height <= 0 || right > width ||
      bottom > height)
    context.deviation(path, line, "img_info.box_outside",
                      "the box " + box_text(v) + " is not a non-empty box inside the " + image);
  if (v.centroid_x < 0 || v.centroid_x >= width || v.centroid_y < 0 || v.centroid_y >= height)
    context.deviation(path, line, "img_info.centroid_outside",
                      "the centroid (" + std::to_string(v.centroid_x) + ", " +
                          std::to_string(v.centroid_y) + ") is outside the " + image);
}

namespace {

void unexpected(Context& context, const Entry& entry, std::string_view expected) {
  context.deviation(entry.path, 0, "tree.unexpected_entry",
                    std::string(entry.directory ? "a folder" : "a file") + " where " +
                        std::string(expected) + " are expected");
}

// The pair index k of {day(2k-1), day(2k)} when the set's days are one pair (exactly both of it
// for partK and partK_cropped; one or both for the detection trees), else nullopt (reported).
std::optional<int> check_days(Context& context, const fs::path& set, TreeKind kind,
                              const std::vector<int>& days) {
  const bool both = kind == TreeKind::part || kind == TreeKind::cropped;
  if (both && days.size() != 2) {
    context.deviation(set, 0, "day.count",
                      std::to_string(days.size()) + " day folders" +
                          (days.empty() ? "" : " (" + day_list(days) + ")") +
                          ": each set of an object has exactly two, one pair of days");
    return std::nullopt;
  }
  if (days.empty()) return std::nullopt;
  const int pair = (days.front() + 1) / 2;
  for (int day : days) {
    if ((day + 1) / 2 == pair) continue;
    context.deviation(set, 0, "day.pair",
                      day_list(days) +
                          " are not one of the pairs {day1, day2}, {day3, day4}, {day5, day6}, "
                          "{day7, day8}");
    return std::nullopt;
  }
  return pair;
}

std::optional<int> walk_set(Context& context, const fs::path& set_path, const DayFolder& set,
                            const std::function<void(const DayFolder&)>& visit) {
  const auto entries = context.list(set_path);
  if (!entries) return std::nullopt;
  std::vector<int> days;
  std::vector<DayFolder> folders;
  for (const Entry& entry : *entries) {
    const std::optional<int> day = day_number(entry.name);
    if (!entry.directory) {
      unexpected(context, entry, "day folders");
    } else if (!day) {
      context.deviation(entry.path, 0, "day.name",
                        "'" + entry.name + "' is not a day folder (day1 .. day8)");
    } else {
      days.push_back(*day);
      DayFolder folder = set;
      folder.path = entry.path;
      folder.day = entry.name;
      folders.push_back(std::move(folder));
    }
  }
  const std::optional<int> pair = check_days(context, set_path, set.kind, days);
  for (const DayFolder& folder : folders) visit(folder);
  return pair;
}

void walk_object(Context& context, const fs::path& object_path, const DayFolder& object,
                 const std::function<void(const DayFolder&)>& visit) {
  const auto entries = context.list(object_path);
  if (!entries) return;
  std::optional<std::pair<int, std::string>> first;  // the first set's pair of days, its name
  for (const Entry& entry : *entries) {
    if (!entry.directory) {
      unexpected(context, entry, "set folders (ROT2D, ROT3D, SCALE, TRANSL, MIX)");
      continue;
    }
    if (!is_set_name(entry.name)) {
      context.deviation(
          entry.path, 0, "set.unknown",
          "'" + entry.name + "' is none of the sets ROT2D, ROT3D, SCALE, TRANSL, MIX");
      continue;
    }
    DayFolder set = object;
    set.set = entry.name;
    const std::optional<int> pair = walk_set(context, entry.path, set, visit);
    if (!pair) continue;
    if (!first) {
      first.emplace(*pair, entry.name);
    } else if (first->first != *pair) {
      context.deviation(entry.path, 0, "day.pair_mismatch",
                        "days " + pair_name(*pair) + " where " + first->second + " has " +
                            pair_name(first->first) +
                            ": an object was acquired on one pair of days for all its sets");
    }
  }
}

void walk_category(Context& context, const fs::path& category_path, const DayFolder& category,
                   const std::function<void(const DayFolder&)>& visit) {
  const auto entries = context.list(category_path);
  if (!entries) return;
  for (const Entry& entry : *entries) {
    if (!entry.directory) {
      unexpected(context, entry, "object folders");
      continue;
    }
    if (!is_object_name(entry.name, category.category)) {
      context.deviation(entry.path, 0, "object.name",
                        "'" + entry.name + "' is not " + category.category +
                            "<N> with N = 1..10 (e.g. " + category.category + "1)");
      continue;
    }
    ++context.counts().objects;
    DayFolder object = category;
    object.object = entry.name;
    walk_object(context, entry.path, object, visit);
  }
}

}  // namespace

void walk_tree(Context& context, const fs::path& top, TreeKind kind, int part,
               const std::function<void(const DayFolder&)>& visit) {
  const auto entries = context.list(top);
  if (!entries) return;
  const bool parted = kind == TreeKind::part || kind == TreeKind::cropped;
  for (const Entry& entry : *entries) {
    if (!entry.directory) {
      unexpected(context, entry, "category folders");
      continue;
    }
    const std::string& name = entry.name;
    if (name.find('_') != std::string::npos) {
      context.deviation(entry.path, 0, "category.underscore",
                        "'" + name +
                            "': category names never contain '_' (file names are "
                            "split on it)");
      continue;
    }
    const int home = part_of_category(name);
    if (home == 0) {
      context.deviation(entry.path, 0, "category.unknown",
                        "'" + name + "' is none of the 20 categories of the release");
      continue;
    }
    if (parted && home != part) {
      context.deviation(entry.path, 0, "category.wrong_part",
                        name + " belongs in part" + std::to_string(home) + " (part" +
                            std::to_string(part) + " holds " +
                            std::string(categories_of_part(part)) + ")");
    }
    DayFolder category{};
    category.kind = kind;
    category.part = part;
    category.category = name;
    walk_category(context, entry.path, category, visit);
  }
}

}  // namespace icub::datasets::release_check
