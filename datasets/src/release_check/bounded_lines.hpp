// Reading untrusted text files line by line without trusting them: a line longer than the limit
// is reported and skipped (never held whole), and fields are split and converted strictly.
#pragma once

#include <cstddef>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace icub::datasets::release_check {

class BoundedLineReader {
 public:
  enum class Status { line, too_long, end };

  BoundedLineReader(std::istream& in, std::size_t max_bytes) : in_(in), max_bytes_(max_bytes) {}

  // The next line without its '\n' (and a trailing '\r'); a last line without '\n' counts.
  Status next(std::string& line);
  int number() const { return number_; }  // 1-based number of the line last returned

 private:
  std::istream& in_;
  std::size_t max_bytes_;
  int number_ = 0;
};

// Whitespace-separated fields (space, tab, '\r'), at most `limit` + 1 of them kept: enough to
// tell a line with too many fields without storing them all.
std::vector<std::string_view> split_fields(std::string_view line, std::size_t limit);

std::optional<double> parse_decimal(std::string_view text);  // finite or not, all of `text`
std::optional<int> parse_int(std::string_view text);         // optional '-', digits, all of it

// "00005481.jpg" with `extension` ".jpg": eight digits and the extension.
bool is_frame_name(std::string_view name, std::string_view extension);
// "00042.png" with 5 digits and ".png": `digits` digits and the extension.
bool is_numbered_name(std::string_view name, std::size_t digits, std::string_view extension);

}  // namespace icub::datasets::release_check
