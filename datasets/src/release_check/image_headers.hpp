// The size of a JPEG or PNG from its header, without decoding it, and whether the file is whole:
// a JPEG's segments before its frame header (SOF) are skipped by their lengths and the file must
// end with the end-of-image marker; a PNG starts with its signature and IHDR chunk and must end
// with the IEND chunk (a file cut short keeps its header but loses its end).
#pragma once

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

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

// What the probes share (jpeg_header.cpp, png_header.cpp).

// A probe that failed, and why.
template <class Probe>
Probe failed_probe(typename Probe::Result result, std::string detail) {
  Probe probe;
  probe.result = result;
  probe.detail = std::move(detail);
  return probe;
}

// An image file opened to read its header and its end.
struct ImageFile {
  std::ifstream in;
  std::uintmax_t size = 0;
  std::string error;  // why it cannot be read; empty when it can
};

inline ImageFile open_image(const std::filesystem::path& path) {
  ImageFile file;
  file.in.open(path, std::ios::binary);
  if (!file.in) {
    file.error = std::strerror(errno);
    return file;
  }
  std::error_code error;
  file.size = std::filesystem::file_size(path, error);
  if (error) file.error = error.message();
  return file;
}

// `count` bytes from `offset` into `out`; false when they cannot all be read.
inline bool read_bytes(std::ifstream& in, std::uintmax_t offset, void* out, std::size_t count) {
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  return static_cast<bool>(in.read(static_cast<char*>(out), static_cast<std::streamsize>(count)));
}

}  // namespace icub::datasets::release_check
