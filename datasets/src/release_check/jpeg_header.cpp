#include <algorithm>
#include <vector>

#include "release_check/image_headers.hpp"

namespace icub::datasets::release_check {
namespace {

using Result = JpegProbe::Result;

constexpr auto failed = failed_probe<JpegProbe>;

bool is_frame_header(int marker) {
  // SOF0..SOF15, without DHT (C4), JPG (C8) and DAC (CC), which share the range.
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

// Bounded: a hostile file cannot make the search read more than this many segments.
constexpr int kMaxSegments = 1024;

}  // namespace

JpegProbe probe_jpeg(const std::filesystem::path& path) {
  ImageFile file = open_image(path);
  if (!file.error.empty()) return failed(Result::unreadable, file.error);
  std::ifstream& in = file.in;
  const std::uintmax_t size = file.size;

  std::uintmax_t position = 0;
  const auto byte = [&]() -> int {
    const int c = in.get();
    if (c != std::char_traits<char>::eof()) ++position;
    return c;
  };
  const auto two_bytes = [&]() -> int {
    const int high = byte(), low = byte();
    if (high < 0 || low < 0) return -1;
    return high << 8 | low;
  };
  if (size < 4 || byte() != 0xFF || byte() != 0xD8)
    return failed(Result::not_jpeg, "does not start with the JPEG start-of-image marker");

  JpegProbe probe;
  bool found = false;
  for (int segment = 0; segment < kMaxSegments && !found; ++segment) {
    const int lead = byte();
    if (lead < 0) return failed(Result::truncated, "ends before its frame header");
    if (lead != 0xFF)
      return failed(Result::malformed, "no segment marker at byte " + std::to_string(position - 1));
    int marker = byte();
    while (marker == 0xFF) marker = byte();  // fill bytes
    if (marker < 0) return failed(Result::truncated, "ends before its frame header");
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) continue;  // no length
    if (marker == 0xD9 || marker == 0xDA)
      return failed(Result::malformed, "image data before any frame header");
    const int length = two_bytes();
    if (length < 0) return failed(Result::truncated, "ends before its frame header");
    if (length < 2)
      return failed(Result::malformed, "a segment of length " + std::to_string(length));
    if (is_frame_header(marker)) {
      if (length < 8) return failed(Result::malformed, "a frame header too short");
      (void)byte();  // sample precision
      probe.height = two_bytes();
      probe.width = two_bytes();
      probe.components = byte();
      if (probe.components < 0) return failed(Result::truncated, "ends inside its frame header");
      found = true;
    } else {
      if (position + std::uintmax_t(length - 2) > size)
        return failed(Result::truncated, "ends inside a segment before its frame header");
      in.seekg(length - 2, std::ios::cur);
      position += std::uintmax_t(length - 2);
    }
  }
  if (!found) return failed(Result::malformed, "no frame header in its first segments");

  // The end: the end-of-image marker, possibly followed by zero padding.
  const std::uintmax_t tail = std::min<std::uintmax_t>(size, 64);
  std::vector<char> last(tail);
  if (!read_bytes(in, size - tail, last.data(), last.size()))
    return failed(Result::unreadable, "cannot read its end");
  std::size_t end = last.size();
  while (end > 0 && last[end - 1] == 0) --end;
  if (end < 2 || static_cast<unsigned char>(last[end - 2]) != 0xFF ||
      static_cast<unsigned char>(last[end - 1]) != 0xD9)
    return failed(Result::truncated, "does not end with the end-of-image marker (cut short?)");
  return probe;
}

}  // namespace icub::datasets::release_check
