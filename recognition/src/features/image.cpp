#include "recognition/image.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"

namespace icub::recognition {

cv::Mat to_grey_float(const cv::Mat& image) {
  if (image.empty()) throw Error("empty image").field("image");
  cv::Mat grey;
  switch (image.channels()) {
    case 1:
      grey = image;
      break;
    case 3:
      cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
      break;
    default:
      throw Error("unsupported channel count " + std::to_string(image.channels())).field("image");
  }
  double scale = 1.0;
  switch (grey.depth()) {
    case CV_8U:
      scale = 1.0 / 255.0;
      break;
    case CV_16U:
      scale = 1.0 / 65535.0;
      break;
    case CV_32F:
    case CV_64F:
      scale = 1.0;
      break;
    default:
      throw Error("unsupported pixel depth").field("image");
  }
  cv::Mat result;
  grey.convertTo(result, CV_32F, scale);
  return result;
}

namespace {

std::uint32_t big_endian(const unsigned char* bytes, int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) value = value << 8 | bytes[i];
  return value;
}

// PNG: the IHDR chunk comes first, width and height as big-endian u32 at bytes 16 and 20.
std::optional<cv::Size> png_size(const std::string& head) {
  static const std::string signature = "\x89PNG\r\n\x1a\n";
  if (head.size() < 24 || head.compare(0, 8, signature) != 0 || head.compare(12, 4, "IHDR") != 0)
    return std::nullopt;
  const auto* bytes = reinterpret_cast<const unsigned char*>(head.data());
  const std::uint32_t width = big_endian(bytes + 16, 4), height = big_endian(bytes + 20, 4);
  if (width > 0x7fffffff || height > 0x7fffffff) return cv::Size(0x7fffffff, 0x7fffffff);
  return cv::Size(static_cast<int>(width), static_cast<int>(height));
}

// JPEG: walk the marker segments up to the first start-of-frame (SOF0–SOF15 but DHT, JPG, DAC).
std::optional<cv::Size> jpeg_size(std::ifstream& in) {
  unsigned char marker[4];
  in.seekg(2);
  while (in.read(reinterpret_cast<char*>(marker), 4)) {
    if (marker[0] != 0xFF) return std::nullopt;
    const int type = marker[1];
    const std::uint32_t length = big_endian(marker + 2, 2);
    if (length < 2) return std::nullopt;
    if (type >= 0xC0 && type <= 0xCF && type != 0xC4 && type != 0xC8 && type != 0xCC) {
      unsigned char frame[5];
      if (!in.read(reinterpret_cast<char*>(frame), 5)) return std::nullopt;
      return cv::Size(static_cast<int>(big_endian(frame + 3, 2)),
                      static_cast<int>(big_endian(frame + 1, 2)));
    }
    in.seekg(length - 2, std::ios::cur);
  }
  return std::nullopt;
}

// PNM: "P5"/"P6", then width and height as decimal text (comments start with '#').
std::optional<cv::Size> pnm_size(const std::string& head) {
  if (head.size() < 2 || head[0] != 'P' || head[1] < '1' || head[1] > '6') return std::nullopt;
  std::int64_t numbers[2] = {0, 0};
  std::size_t at = 2;
  for (std::int64_t& number : numbers) {
    while (at < head.size() &&
           (std::isspace(static_cast<unsigned char>(head[at])) || head[at] == '#')) {
      if (head[at] == '#')
        while (at < head.size() && head[at] != '\n') ++at;
      else
        ++at;
    }
    if (at >= head.size() || !std::isdigit(static_cast<unsigned char>(head[at])))
      return std::nullopt;
    while (at < head.size() && std::isdigit(static_cast<unsigned char>(head[at])) &&
           number <= 0x7fffffff)
      number = number * 10 + (head[at++] - '0');
  }
  return cv::Size(static_cast<int>(std::min<std::int64_t>(numbers[0], 0x7fffffff)),
                  static_cast<int>(std::min<std::int64_t>(numbers[1], 0x7fffffff)));
}

}  // namespace

std::optional<cv::Size> declared_image_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (auto size = png_size(head)) return size;
  if (auto size = pnm_size(head)) return size;
  if (head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0xFF &&
      static_cast<unsigned char>(head[1]) == 0xD8) {
    in.clear();
    return jpeg_size(in);
  }
  return std::nullopt;
}

void check_declared_image_size(const std::string& path) {
  const auto size = declared_image_size(path);
  // OpenCV sniffs the format from the bytes, whatever the name, and its own limit is 2^30
  // pixels: a file whose size is not read here is not handed to it.
  if (!size)
    throw Error(
        "cannot read image (missing, or not a PNG, JPEG or PNM file with a readable header)")
        .file(path);
  if (static_cast<std::int64_t>(size->width) * size->height > kMaxImagePixels) {
    throw Error("the image declares " + std::to_string(size->width) + "×" +
                std::to_string(size->height) + " pixels; at most " +
                std::to_string(kMaxImagePixels) + " (4096 × 4096) are read")
        .file(path);
  }
}

cv::Mat read_image(const std::string& path) {
  check_declared_image_size(path);
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    // OpenCV throws, rather than returning no image, for some headers it refuses (a BMP's size).
    throw Error("cannot read image (OpenCV refused its header or data)").file(path);
  }
  if (image.empty())
    throw Error("cannot read image (missing, unreadable or not an image)").file(path);
  return image;
}

}  // namespace icub::recognition
