#include "release_check/bounded_lines.hpp"

#include <cctype>
#include <charconv>

namespace icub::datasets::release_check {

BoundedLineReader::Status BoundedLineReader::next(std::string& line) {
  line.clear();
  std::streambuf* buffer = in_.rdbuf();
  bool any = false, too_long = false;
  for (;;) {
    const int c = buffer->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      if (!any) return Status::end;
      break;
    }
    any = true;
    if (c == '\n') break;
    if (too_long) continue;  // drain the rest of the line
    if (line.size() == max_bytes_) {
      too_long = true;
      line.clear();
      continue;
    }
    line.push_back(static_cast<char>(c));
  }
  ++number_;
  if (too_long) return Status::too_long;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return Status::line;
}

std::vector<std::string_view> split_fields(std::string_view line, std::size_t limit) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (i < line.size() && fields.size() <= limit) {
    while (i < line.size() && blank(line[i])) ++i;
    if (i == line.size()) break;
    std::size_t end = i;
    while (end < line.size() && !blank(line[end])) ++end;
    fields.push_back(line.substr(i, end - i));
    i = end;
  }
  return fields;
}

std::optional<double> parse_decimal(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || text.empty()) return std::nullopt;
  return value;
}

std::optional<int> parse_int(std::string_view text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || text.empty()) return std::nullopt;
  return value;
}

bool is_frame_name(std::string_view name, std::string_view extension) {
  return is_numbered_name(name, 8, extension);
}

bool is_numbered_name(std::string_view name, std::size_t digits, std::string_view extension) {
  if (name.size() != digits + extension.size() || !name.ends_with(extension)) return false;
  for (std::size_t i = 0; i < digits; ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

}  // namespace icub::datasets::release_check
