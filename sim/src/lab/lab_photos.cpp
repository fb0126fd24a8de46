// Lab photos (sim/lab/lab_photos.hpp): listing, header checks before decoding, downsizing.
#include "sim/lab/lab_photos.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

#include "common/error.hpp"

namespace icub::sim {
namespace fs = std::filesystem;
namespace {

constexpr std::uintmax_t kMaxFileBytes = 64ull << 20;
constexpr double kMaxPixels = 50e6;
constexpr int kMaxSide = 16384;

std::string lower_extension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool is_photo_name(const fs::path& path) {
  const std::string extension = lower_extension(path);
  return extension == ".png" || extension == ".jpg" || extension == ".jpeg";
}

unsigned read_big_endian(const std::string& bytes, std::size_t at, int count) {
  unsigned value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

// Width × height from a PNG's IHDR or a JPEG's start-of-frame marker; empty if neither parses.
std::optional<cv::Size> declared_size(const std::string& bytes) {
  static const std::string png_signature = "\x89PNG\r\n\x1a\n";
  if (bytes.size() >= 24 && bytes.compare(0, 8, png_signature) == 0 &&
      bytes.compare(12, 4, "IHDR") == 0) {
    const unsigned w = read_big_endian(bytes, 16, 4), h = read_big_endian(bytes, 20, 4);
    if (w > 0 && h > 0 && w <= 1u << 30 && h <= 1u << 30)
      return cv::Size(static_cast<int>(w), static_cast<int>(h));
    return std::nullopt;
  }
  if (bytes.size() < 4 || static_cast<unsigned char>(bytes[0]) != 0xFF ||
      static_cast<unsigned char>(bytes[1]) != 0xD8)
    return std::nullopt;
  std::size_t at = 2;
  while (at + 4 <= bytes.size()) {
    if (static_cast<unsigned char>(bytes[at]) != 0xFF) return std::nullopt;
    const unsigned marker = static_cast<unsigned char>(bytes[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    const unsigned length = read_big_endian(bytes, at + 2, 2);
    const bool frame =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame && at + 9 <= bytes.size()) {
      const unsigned h = read_big_endian(bytes, at + 5, 2), w = read_big_endian(bytes, at + 7, 2);
      if (w == 0 || h == 0) return std::nullopt;
      return cv::Size(static_cast<int>(w), static_cast<int>(h));
    }
    if (length < 2) return std::nullopt;
    at += 2 + length;
  }
  return std::nullopt;
}

}  // namespace

std::vector<fs::path> list_lab_photos(const fs::path& directory) {
  std::error_code error;
  if (directory.empty()) throw Error("no photo directory given").field("backgrounds");
  if (!fs::is_directory(directory, error))
    throw Error("not a directory of photos (missing?)").file(directory.string());
  std::vector<fs::path> photos;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const fs::path& path = entry.path();
    if (path.filename().string().starts_with(".")) continue;
    if (!is_photo_name(path) || !entry.is_regular_file())
      throw Error("not a PNG or JPEG photo (only *.png, *.jpg, *.jpeg files belong here)")
          .file(path.string());
    photos.push_back(path);
    if (photos.size() > kMaxLabPhotos)
      throw Error("more than " + std::to_string(kMaxLabPhotos) + " photos")
          .file(directory.string());
  }
  if (error) throw Error("cannot list the directory: " + error.message()).file(directory.string());
  if (photos.empty()) throw Error("no PNG or JPEG photo in the directory").file(directory.string());
  std::sort(photos.begin(), photos.end());
  return photos;
}

cv::Mat load_lab_photo(const fs::path& path, int max_side) {
  const std::string name = path.string();
  std::error_code error;
  const std::uintmax_t bytes_on_disk = fs::file_size(path, error);
  if (error) throw Error("cannot read the photo: " + error.message()).file(name);
  if (bytes_on_disk > kMaxFileBytes) throw Error("photo larger than 64 MiB").file(name);
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(bytes_on_disk), '\0');
  if (!in || !in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw Error("cannot read the photo").file(name);
  const std::optional<cv::Size> size = declared_size(bytes);
  if (!size) throw Error("not a readable PNG or JPEG image").file(name);
  if (size->width > kMaxSide || size->height > kMaxSide ||
      double(size->width) * size->height > kMaxPixels)
    throw Error("photo of " + std::to_string(size->width) + "x" + std::to_string(size->height) +
                " px is too large (at most 50 megapixels, 16384 px a side)")
        .file(name);
  // JPEGs decode at 1/2, 1/4 or 1/8 scale directly when the photo is much larger than needed.
  int flag = cv::IMREAD_COLOR;
  const int longer = std::max(size->width, size->height);
  if (longer >= 8 * max_side)
    flag = cv::IMREAD_REDUCED_COLOR_8;
  else if (longer >= 4 * max_side)
    flag = cv::IMREAD_REDUCED_COLOR_4;
  else if (longer >= 2 * max_side)
    flag = cv::IMREAD_REDUCED_COLOR_2;
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8U, bytes.data());
  cv::Mat image;
  try {
    image = cv::imdecode(encoded, flag);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) throw Error("cannot decode the photo (damaged?)").file(name);
  const int side = std::max(image.cols, image.rows);
  if (side > max_side) {
    const double scale = double(max_side) / side;
    cv::resize(image, image,
               cv::Size(std::max(1, int(std::lround(image.cols * scale))),
                        std::max(1, int(std::lround(image.rows * scale)))),
               0, 0, cv::INTER_AREA);
  }
  return image;
}

void check_lab_photos(const fs::path& directory) {
  for (const fs::path& photo : list_lab_photos(directory)) load_lab_photo(photo);
}

}  // namespace icub::sim
