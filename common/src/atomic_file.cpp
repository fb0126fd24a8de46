#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "common/error.hpp"

namespace icub {

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path, FileSync sync)
    : path_(std::move(path)), sync_(sync) {
  const std::filesystem::path directory =
      path_.has_parent_path() ? path_.parent_path() : std::filesystem::path(".");
  std::string name = ".";
  name += path_.filename().string();
  name += ".tmp-XXXXXX";
  std::string pattern = (directory / name).string();
  fd_ = ::mkstemp(pattern.data());
  if (fd_ < 0) fail("cannot create a temporary file to write", errno);
  temporary_ = pattern;
  // mkstemp creates 0600 files; dataset files are meant to be read by others: 0644. (Not from
  // the umask: reading it means setting it, which races with other writer threads.)
  ::fchmod(fd_, 0644);
}

AtomicFileWriter::~AtomicFileWriter() {
  discard();
}

void AtomicFileWriter::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
}

void AtomicFileWriter::fail(const std::string& what, int error_number) {
  discard();
  throw Error(what + ": " + std::strerror(error_number)).file(path_.string());
}

void AtomicFileWriter::write(std::span<const unsigned char> bytes) {
  if (fd_ < 0) throw Error("write after commit or failure").file(path_.string());
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write", errno);
    if (n == 0) fail("cannot write", EIO);
    written += std::size_t(n);
  }
}

void AtomicFileWriter::write(std::string_view text) {
  write(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
}

void AtomicFileWriter::commit() {
  if (fd_ < 0) throw Error("commit after commit or failure").file(path_.string());
  if (sync_ == FileSync::fsync && ::fsync(fd_) != 0) fail("cannot flush to disk", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot close", errno);
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) fail("cannot rename into place", errno);
  temporary_.clear();
}

void write_file_atomically(const std::filesystem::path& path, std::span<const unsigned char> bytes,
                           FileSync sync) {
  AtomicFileWriter writer(path, sync);
  writer.write(bytes);
  writer.commit();
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           FileSync sync) {
  AtomicFileWriter writer(path, sync);
  writer.write(text);
  writer.commit();
}

void ImageWriteOptions::check() const {
  if ((png_compression < 0 || png_compression > 9) && png_compression != kPngFastest)
    throw usage_error("must be in [0, 9] or kPngFastest (-1)", "ImageWriteOptions.png_compression");
  if (jpeg_quality < 0 || jpeg_quality > 100)
    throw usage_error("must be in [0, 100]", "ImageWriteOptions.jpeg_quality");
}

ImageFormat image_format_for(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".png") return ImageFormat::png;
  if (extension == ".jpg" || extension == ".jpeg") return ImageFormat::jpeg;
  throw Error("unsupported image extension '" + extension + "' (expected .png, .jpg or .jpeg)")
      .file(path.string());
}

std::vector<unsigned char> encode_image(const cv::Mat& image, ImageFormat format,
                                        const ImageWriteOptions& options) {
  options.check();
  if (image.empty()) throw Error("cannot encode an empty image").field("image");
  std::vector<int> parameters;
  if (format == ImageFormat::png) {
    // No parameters is how OpenCV selects its speed setting (SUB filter, level 1, RLE).
    if (options.png_compression != kPngFastest)
      parameters = {cv::IMWRITE_PNG_COMPRESSION, options.png_compression};
  } else {
    if (image.depth() != CV_8U) throw Error("JPEG needs an 8-bit image").field("image");
    parameters = {cv::IMWRITE_JPEG_QUALITY, options.jpeg_quality};
  }
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(format == ImageFormat::png ? ".png" : ".jpg", image, bytes, parameters);
  } catch (const cv::Exception& e) {
    throw Error(std::string("cannot encode the image: ") + e.what()).field("image");
  }
  if (!ok) throw Error("cannot encode the image").field("image");
  return bytes;
}

void write_image_atomically(const std::filesystem::path& path, const cv::Mat& image,
                            const ImageWriteOptions& options) {
  write_image_atomically(path, image, image_format_for(path), options);
}

void write_image_atomically(const std::filesystem::path& path, const cv::Mat& image,
                            ImageFormat format, const ImageWriteOptions& options) {
  std::vector<unsigned char> bytes;
  try {
    bytes = encode_image(image, format, options);
  } catch (Error& e) {
    e.file(path.string());
    throw;
  }
  write_file_atomically(path, bytes, options.sync);
}

}  // namespace icub
