#include "recognition/image.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/error.hpp"
#include "features/image_file_checks.hpp"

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

// Image files larger than this are refused before they are read: the largest accepted image,
// 4096 × 4096 × 16-bit RGB stored uncompressed, takes 96 MiB.
constexpr std::uintmax_t kMaxImageFileBytes = 256ULL << 20;
constexpr std::int64_t kMaxJpegScanPixels = 16LL * 4096 * 4096;

std::vector<unsigned char> read_bytes(const std::string& path, std::uintmax_t limit) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw Error("cannot read image: " + error.message()).file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the image").file(path);
  std::vector<unsigned char> bytes(std::min(size, limit));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

void check_size(const cv::Size& size, const std::string& path) {
  if (static_cast<std::int64_t>(size.width) * size.height > kMaxImagePixels) {
    throw Error("the image declares " + std::to_string(size.width) + "×" +
                std::to_string(size.height) + " pixels; at most " +
                std::to_string(kMaxImagePixels) + " (4096 × 4096) are read")
        .file(path);
  }
}

}  // namespace

std::optional<cv::Size> declared_image_size(const std::string& path) {
  try {
    return detail::declared_size_of(read_bytes(path, 1 << 20));  // headers come first
  } catch (const Error&) {
    return std::nullopt;
  }
}

cv::Mat read_image(const std::string& path) {
  std::error_code error;
  if (std::filesystem::file_size(path, error) > kMaxImageFileBytes && !error)
    throw Error("the image file is larger than 256 MiB").file(path);
  const std::vector<unsigned char> bytes = read_bytes(path, kMaxImageFileBytes);
  // A declared size is checked first (the most telling refusal of a hostile header), damage
  // next: a PNG cut inside its header says so rather than "no readable header".
  const std::optional<cv::Size> size = detail::declared_size_of(bytes);
  if (size) check_size(*size, path);
  // Decoding costs about one pass over the image per scan; a real progressive JPEG has about
  // ten. The budget admits 16 scans of the largest image read, more of smaller ones.
  if (const int scans = detail::jpeg_scan_count(bytes);
      size && static_cast<std::int64_t>(scans) * size->width * size->height > kMaxJpegScanPixels) {
    throw Error("the JPEG has " + std::to_string(scans) + " scans of " +
                std::to_string(size->width) + "×" + std::to_string(size->height) +
                " pixels; at most " + std::to_string(kMaxJpegScanPixels) +
                " scan-pixels are decoded")
        .file(path);
  }
  if (const auto damage = detail::damage_of(bytes)) throw Error(*damage).file(path);
  // OpenCV sniffs the format from the bytes, whatever the name, and its own limit is 2^30 pixels:
  // a file whose size is not read here is not handed to it.
  if (!size)
    throw Error(
        "cannot read image (missing, or not a PNG, JPEG or PNM file with a readable header)")
        .file(path);
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    // OpenCV throws, rather than returning no image, for some headers it refuses.
    throw Error("cannot read image (OpenCV refused its header or data)").file(path);
  }
  if (image.empty()) throw Error("cannot read image (not an image OpenCV can decode)").file(path);
  return image;
}

}  // namespace icub::recognition
