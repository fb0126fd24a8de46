#include "release_check/release_lines.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "release_check/bounded_lines.hpp"

namespace icub::datasets::release_check {
namespace {

constexpr std::array<std::string_view, 10> kImgInfoFields{
    "name", "img_t", "bb_t", "bb_cx", "bb_cy", "bbpxN", "bb_tlx", "bb_tly", "bb_w", "bb_h"};
constexpr std::array<std::string_view, 15> kLrFields{
    "imgR_name", "imgR_t", "bbR_t",   "bbR_cx",  "bbR_cy",  "imgL_name", "imgL_t", "bbL_t",
    "bbL_cx",    "bbL_cy", "bbL_pxN", "bbL_tlx", "bbL_tly", "bbL_w",     "bbL_h"};

std::string quoted(std::string_view text) {
  std::string result = "'";
  result.append(text).push_back('\'');
  return result;
}

// Reads fields[i] into the value (a time stamp is `%f`, the rest `%d`).
class FieldReader {
 public:
  FieldReader(const std::vector<std::string_view>& fields, const std::string_view* names)
      : fields_(fields), names_(names) {}

  std::string_view text(std::size_t i) const { return fields_[i]; }
  bool time(std::size_t i, double& out) {
    const std::optional<double> value = parse_decimal(fields_[i]);
    if (value && std::isfinite(*value)) {
      out = *value;
      return true;
    }
    problem = FieldProblem{std::string(names_[i]), quoted(fields_[i]) + " is not a finite number"};
    return false;
  }
  bool integer(std::size_t i, int& out) {
    if (const std::optional<int> value = parse_int(fields_[i])) {
      out = *value;
      return true;
    }
    problem = FieldProblem{std::string(names_[i]), quoted(fields_[i]) + " is not an integer"};
    return false;
  }
  std::optional<FieldProblem> problem;

 private:
  const std::vector<std::string_view>& fields_;
  const std::string_view* names_;
};

std::optional<FieldProblem> field_count(std::size_t expected, std::size_t found) {
  // split_fields stops one past the expected number
  return FieldProblem{"fields", std::to_string(found) + (found > expected ? " or more" : "") +
                                    " fields, not " + std::to_string(expected)};
}

// Fields first..first+9 of an img_info line (the left half of an LR line has the same shape
// without its own name, which the caller reads).
bool read_box_fields(FieldReader& reader, std::size_t first, ReleasedImgInfoLine& out) {
  return reader.time(first, out.image_time) && reader.time(first + 1, out.box_time) &&
         reader.integer(first + 2, out.centroid_x) && reader.integer(first + 3, out.centroid_y) &&
         reader.integer(first + 4, out.blob_pixels) && reader.integer(first + 5, out.top_left_x) &&
         reader.integer(first + 6, out.top_left_y) && reader.integer(first + 7, out.width) &&
         reader.integer(first + 8, out.height);
}

}  // namespace

std::optional<FieldProblem> read_img_info_fields(std::string_view line, ReleasedImgInfoLine& out) {
  const std::vector<std::string_view> fields = split_fields(line, kImgInfoFields.size());
  if (fields.size() != kImgInfoFields.size())
    return field_count(kImgInfoFields.size(), fields.size());
  FieldReader reader(fields, kImgInfoFields.data());
  out.name = std::string(fields[0]);
  read_box_fields(reader, 1, out);
  return reader.problem;
}

std::optional<FieldProblem> read_img_info_lr_fields(std::string_view line, ImgInfoLrLine& out) {
  const std::vector<std::string_view> fields = split_fields(line, kLrFields.size());
  if (fields.size() != kLrFields.size()) return field_count(kLrFields.size(), fields.size());
  FieldReader reader(fields, kLrFields.data());
  out.right_name = std::string(fields[0]);
  out.left.name = std::string(fields[5]);
  (void)(reader.time(1, out.right_image_time) && reader.time(2, out.right_box_time) &&
         reader.integer(3, out.right_centroid_x) && reader.integer(4, out.right_centroid_y) &&
         read_box_fields(reader, 6, out.left));
  return reader.problem;
}

}  // namespace icub::datasets::release_check

namespace icub::datasets {
namespace {

[[noreturn]] void throw_problem(const release_check::FieldProblem& problem) {
  throw Error(problem.message).field(problem.field);
}

}  // namespace

ReleasedImgInfoLine parse_released_img_info_line(std::string_view text) {
  ReleasedImgInfoLine line;
  if (const auto problem = release_check::read_img_info_fields(text, line)) throw_problem(*problem);
  return line;
}

ImgInfoLrLine parse_img_info_lr_line(std::string_view text) {
  ImgInfoLrLine line;
  if (const auto problem = release_check::read_img_info_lr_fields(text, line))
    throw_problem(*problem);
  return line;
}

}  // namespace icub::datasets
