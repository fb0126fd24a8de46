#include "features/image_file_checks.hpp"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string_view>

namespace icub::recognition::detail {
namespace {

std::uint32_t big_endian(const unsigned char* bytes, int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) value = value << 8 | bytes[i];
  return value;
}

bool is_png(std::span<const unsigned char> bytes) {
  static constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 8 && std::equal(signature, signature + 8, bytes.begin());
}

bool is_jpeg(std::span<const unsigned char> bytes) {
  return bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8;
}

int clamp_to_int(std::uint64_t value) {
  return static_cast<int>(std::min<std::uint64_t>(value, 0x7fffffff));
}

// PNG: the IHDR chunk comes first, width and height as big-endian u32 at bytes 16 and 20.
std::optional<cv::Size> png_size(std::span<const unsigned char> bytes) {
  if (!is_png(bytes) || bytes.size() < 24 ||
      std::string_view(reinterpret_cast<const char*>(&bytes[12]), 4) != "IHDR")
    return std::nullopt;
  return cv::Size(clamp_to_int(big_endian(&bytes[16], 4)), clamp_to_int(big_endian(&bytes[20], 4)));
}

// JPEG: walk the marker segments up to the first start-of-frame (SOF0–SOF15 but DHT, JPG, DAC).
std::optional<cv::Size> jpeg_size(std::span<const unsigned char> bytes) {
  std::size_t at = 2;
  while (at + 4 <= bytes.size()) {
    if (bytes[at] != 0xFF) return std::nullopt;
    const int type = bytes[at + 1];
    const std::uint32_t length = big_endian(&bytes[at + 2], 2);
    if (length < 2) return std::nullopt;
    if (type >= 0xC0 && type <= 0xCF && type != 0xC4 && type != 0xC8 && type != 0xCC) {
      if (at + 9 > bytes.size()) return std::nullopt;
      return cv::Size(static_cast<int>(big_endian(&bytes[at + 7], 2)),
                      static_cast<int>(big_endian(&bytes[at + 5], 2)));
    }
    at += 2 + length;
  }
  return std::nullopt;
}

// PNM: "P1"…"P6", then width and height as decimal text (comments start with '#').
std::optional<cv::Size> pnm_size(std::span<const unsigned char> bytes) {
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] < '1' || bytes[1] > '6') return std::nullopt;
  std::uint64_t numbers[2] = {0, 0};
  std::size_t at = 2;
  for (std::uint64_t& number : numbers) {
    while (at < bytes.size() && (std::isspace(bytes[at]) || bytes[at] == '#')) {
      if (bytes[at] == '#')
        while (at < bytes.size() && bytes[at] != '\n') ++at;
      else
        ++at;
    }
    if (at >= bytes.size() || !std::isdigit(bytes[at])) return std::nullopt;
    while (at < bytes.size() && std::isdigit(bytes[at]) && number <= 0x7fffffff)
      number = number * 10 + (bytes[at++] - '0');
  }
  return cv::Size(clamp_to_int(numbers[0]), clamp_to_int(numbers[1]));
}

std::optional<std::string> png_damage(std::span<const unsigned char> bytes) {
  std::size_t at = 8;
  while (at < bytes.size()) {
    const std::string where = " at byte " + std::to_string(at);
    if (at + 8 > bytes.size())
      return "the PNG is truncated: it ends inside the chunk header" + where;
    const std::uint64_t length = big_endian(&bytes[at], 4);
    const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    if (at + 12 + length > bytes.size()) {
      return "the PNG is truncated: chunk " + type + where + " needs " +
             std::to_string(12 + length) + " bytes, the file ends at byte " +
             std::to_string(bytes.size());
    }
    // The CRC covers the type and the data. zlib's crc32 takes at most 4 GiB per call, and a
    // chunk's length is at most 2^32 − 1 bytes.
    const auto crc = crc32(0, &bytes[at + 4], static_cast<uInt>(4 + length));
    if (crc != big_endian(&bytes[at + 8 + length], 4))
      return "the PNG is damaged: chunk " + type + where + " fails its checksum";
    if (type == "IEND") return std::nullopt;
    at += 12 + length;
  }
  return "the PNG is truncated: it has no IEND chunk";
}

std::optional<std::string> jpeg_damage(std::span<const unsigned char> bytes) {
  // The end-of-image marker FF D9 closes the file; some writers append a few padding bytes.
  constexpr std::size_t kTail = 4096;
  const std::size_t from = bytes.size() > kTail ? bytes.size() - kTail : 2;
  for (std::size_t at = bytes.size() - 1; at > from; --at)
    if (bytes[at - 1] == 0xFF && bytes[at] == 0xD9) return std::nullopt;
  return "the JPEG is truncated: it has no end-of-image marker";
}

}  // namespace

int jpeg_scan_count(std::span<const unsigned char> bytes) {
  if (!is_jpeg(bytes)) return 0;
  int scans = 0;
  std::size_t at = 2;
  while (at + 4 <= bytes.size()) {
    if (bytes[at] != 0xFF) return scans;
    const int type = bytes[at + 1];
    if (type == 0xFF) {  // a fill byte
      ++at;
      continue;
    }
    if (type == 0xD9) return scans;                        // end of image
    if (type == 0x01 || (type >= 0xD0 && type <= 0xD7)) {  // markers without a length
      at += 2;
      continue;
    }
    at += 2 + big_endian(&bytes[at + 2], 2);
    if (type != 0xDA) continue;
    ++scans;
    // The entropy-coded data runs to the next marker: 0xFF not followed by 0x00 (a stuffed
    // byte) or a restart marker.
    while (at + 1 < bytes.size() && !(bytes[at] == 0xFF && bytes[at + 1] != 0x00 &&
                                      (bytes[at + 1] < 0xD0 || bytes[at + 1] > 0xD7)))
      ++at;
  }
  return scans;
}

std::optional<cv::Size> declared_size_of(std::span<const unsigned char> bytes) {
  if (auto size = png_size(bytes)) return size;
  if (auto size = pnm_size(bytes)) return size;
  if (is_jpeg(bytes)) return jpeg_size(bytes);
  return std::nullopt;
}

std::optional<std::string> damage_of(std::span<const unsigned char> bytes) {
  if (is_png(bytes)) return png_damage(bytes);
  if (is_jpeg(bytes)) return jpeg_damage(bytes);
  return std::nullopt;
}

}  // namespace icub::recognition::detail
