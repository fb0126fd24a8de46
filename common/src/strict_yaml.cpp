// Reading a YAML file's text with a size limit (see strict_yaml.hpp).
#include "common/strict_yaml.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace icub::yaml {

std::string read_yaml_file(const std::string& path, const std::string& what,
                           std::uintmax_t max_bytes) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error) throw Error("cannot open the " + what + ": " + error.message()).file(path);
  if (bytes > max_bytes) {
    throw Error("the " + what + " has " + std::to_string(bytes) + " bytes; at most " +
                std::to_string(max_bytes) + " are read")
        .file(path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the " + what).file(path);
  std::string text(static_cast<std::size_t>(bytes), '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  if (in.gcount() != static_cast<std::streamsize>(bytes))
    throw Error("cannot read the " + what).file(path);
  return text;
}

namespace {

// The offset of the first byte that does not belong to a well-formed UTF-8 sequence (overlong
// forms, surrogates and code points above U+10FFFF included), or text.size().
std::size_t invalid_utf8_offset(const std::string& text) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  std::size_t at = 0;
  while (at < text.size()) {
    const unsigned char lead = bytes[at];
    std::size_t length = 1;
    unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
    if (lead < 0x80) {
      ++at;
      continue;
    } else if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) low = 0xA0;
      if (lead == 0xED) high = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) low = 0x90;
      if (lead == 0xF4) high = 0x8F;
    } else {
      return at;
    }
    if (at + length > text.size() || bytes[at + 1] < low || bytes[at + 1] > high) return at;
    for (std::size_t i = 2; i < length; ++i)
      if (bytes[at + i] < 0x80 || bytes[at + i] > 0xBF) return at;
    at += length;
  }
  return at;
}

// The offset of the first control character YAML does not allow in a stream (C0 controls other
// than tab, line feed and carriage return, and DEL), or text.size(). yaml-cpp reads a NUL inside
// a scalar as an escape of the next byte (NUL then "_" gave a lone byte 0xA0, not UTF-8).
std::size_t control_character_offset(const std::string& text) {
  for (std::size_t at = 0; at < text.size(); ++at) {
    const auto c = static_cast<unsigned char>(text[at]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) return at;
  }
  return text.size();
}

}  // namespace

YAML::Node load_yaml(const std::string& text, const std::string& source) {
  const auto line_of = [&](std::size_t at) {
    return int(1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
  };
  if (const std::size_t bad = invalid_utf8_offset(text); bad < text.size())
    throw Error("not UTF-8 text (byte " + std::to_string(bad) + ")")
        .file(source)
        .line(line_of(bad));
  if (const std::size_t bad = control_character_offset(text); bad < text.size()) {
    const auto code = static_cast<unsigned char>(text[bad]);
    throw Error("a control character (0x" + std::string(1, "0123456789ABCDEF"[code >> 4]) +
                "0123456789ABCDEF"[code & 15] + ") at byte " + std::to_string(bad) +
                " is not allowed in YAML")
        .file(source)
        .line(line_of(bad));
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error("YAML syntax error: " + e.msg).file(source).line(e.mark.line + 1);
  }
}

}  // namespace icub::yaml
