#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "release_check/image_headers.hpp"

namespace icub::datasets::release_check {
namespace {

using Result = PngProbe::Result;

constexpr auto failed = failed_probe<PngProbe>;

constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
// Length 0, "IEND" and its CRC: the last 12 bytes of every PNG.
constexpr std::array<unsigned char, 12> kEnd{0,   0,   0,    0,    'I',  'E',
                                             'N', 'D', 0xAE, 0x42, 0x60, 0x82};
// The signature, IHDR (length, type, 13 bytes of data, CRC): where the image data starts.
constexpr std::uintmax_t kHeaderBytes = 8 + 4 + 4 + 13 + 4;

std::uint32_t big_endian(const unsigned char* bytes) {
  return std::uint32_t(bytes[0]) << 24 | std::uint32_t(bytes[1]) << 16 |
         std::uint32_t(bytes[2]) << 8 | std::uint32_t(bytes[3]);
}

// The channels of a colour type at a bit depth it allows, or 0.
int channels_of(int colour_type, int bit_depth) {
  const auto depth_in = [&](std::initializer_list<int> depths) {
    for (int d : depths)
      if (d == bit_depth) return true;
    return false;
  };
  switch (colour_type) {
    case 0:
      return depth_in({1, 2, 4, 8, 16}) ? 1 : 0;
    case 2:
      return depth_in({8, 16}) ? 3 : 0;
    case 3:
      return depth_in({1, 2, 4, 8}) ? 3 : 0;
    case 4:
      return depth_in({8, 16}) ? 2 : 0;
    case 6:
      return depth_in({8, 16}) ? 4 : 0;
    default:
      return 0;
  }
}

}  // namespace

PngProbe probe_png(const std::filesystem::path& path) {
  ImageFile file = open_image(path);
  if (!file.error.empty()) return failed(Result::unreadable, file.error);
  const std::uintmax_t size = file.size;

  std::array<unsigned char, kHeaderBytes> header{};
  const std::uintmax_t head = std::min<std::uintmax_t>(size, kHeaderBytes);
  if (!read_bytes(file.in, 0, header.data(), head))
    return failed(Result::unreadable, "cannot read its header");
  if (size < kSignature.size() || !std::equal(kSignature.begin(), kSignature.end(), header.begin()))
    return failed(Result::not_png, "does not start with the PNG signature");
  if (size < kHeaderBytes) return failed(Result::truncated, "ends inside its IHDR header");
  if (big_endian(&header[8]) != 13 || std::memcmp(&header[12], "IHDR", 4) != 0)
    return failed(Result::malformed, "its first chunk is not a 13-byte IHDR");
  const std::uint32_t width = big_endian(&header[16]), height = big_endian(&header[20]);
  if (width == 0 || height == 0 || width > 0x7FFFFFFFu || height > 0x7FFFFFFFu)
    return failed(Result::malformed, "a size of " + std::to_string(width) + "×" +
                                         std::to_string(height) + " in its IHDR header");
  const int channels = channels_of(header[25], header[24]);
  if (channels == 0)
    return failed(Result::malformed, "colour type " + std::to_string(header[25]) +
                                         " at bit depth " + std::to_string(header[24]));

  // The end: IEND right after the image data.
  if (size < kHeaderBytes + kEnd.size())
    return failed(Result::truncated, "ends before the IEND chunk (cut short?)");
  std::array<unsigned char, kEnd.size()> last{};
  if (!read_bytes(file.in, size - kEnd.size(), last.data(), last.size()))
    return failed(Result::unreadable, "cannot read its end");
  if (last != kEnd)
    return failed(Result::truncated, "does not end with the IEND chunk (cut short?)");
  PngProbe probe;
  probe.width = int(width);
  probe.height = int(height);
  probe.channels = channels;
  return probe;
}

}  // namespace icub::datasets::release_check
