// The size of a JPEG from its frame header (SOF), without decoding it: the segments before the
// header are skipped by their lengths, and the file must end with the end-of-image marker (a
// file cut short keeps its header but loses its end).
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

}  // namespace icub::datasets::release_check
