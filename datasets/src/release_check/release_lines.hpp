// The img_info.txt and img_info_LR.txt line parsers without exceptions, for the checker: a bad
// line of a hostile tree is one deviation, and there may be many.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "datasets/icubworld_release_check.hpp"

namespace icub::datasets::release_check {

struct FieldProblem {
  std::string field;  // "bb_w", or "fields" when their number is wrong
  std::string message;
};

std::optional<FieldProblem> read_img_info_fields(std::string_view line, ReleasedImgInfoLine& out);
std::optional<FieldProblem> read_img_info_lr_fields(std::string_view line, ImgInfoLrLine& out);

}  // namespace icub::datasets::release_check
