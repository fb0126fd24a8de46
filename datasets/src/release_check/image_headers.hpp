// The size of a JPEG or PNG from its header, without decoding it, and whether the file is whole:
// a JPEG's segments before its frame header (SOF) are skipped by their lengths and the file must
// end with the end-of-image marker; a PNG starts with its signature and IHDR chunk and must end
// with the IEND chunk (a file cut short keeps its header but loses its end).
#pragma once

#include <filesystem>
#include <string>

namespace icub::datasets::release_check {

struct JpegProbe {
  enum class Result { ok, unreadable, not_jpeg, malformed, truncated };
  Result result = Result::ok;
  std::string detail;  // why, when not ok
  int width = 0;
  int height = 0;
  int components = 0;
};

JpegProbe probe_jpeg(const std::filesystem::path& path);

struct PngProbe {
  enum class Result { ok, unreadable, not_png, malformed, truncated };
  Result result = Result::ok;
  std::string detail;  // why, when not ok
  int width = 0;
  int height = 0;
  int channels = 0;  // 1 grey, 2 grey and alpha, 3 colour (or a palette), 4 colour and alpha
};

PngProbe probe_png(const std::filesystem::path& path);

}  // namespace icub::datasets::release_check
