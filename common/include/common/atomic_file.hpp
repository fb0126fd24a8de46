// Atomic file writes — how every file of a generated dataset reaches the disk, so that a killed
// run, a full disk or an unwritable directory never leaves a half-written file under its final
// name.
//
// A file is written to a temporary name in the same directory (".<name>.tmp-XXXXXX", created
// with mkstemp), fsync'ed, then renamed onto the final name (rename is atomic within a file
// system). On any error the temporary is removed and an icub::Error is thrown that names the
// final path and the OS reason (strerror: "No space left on device", "Not a directory", ...).
// FileSync::none skips the fsync: a killed process still never leaves a partial file under the
// final name (only a power loss could); the dataset writer uses it for images (an fsync per file
// costs more than a frame's budget, docs/tuning.md#file-sync) and syncs the file system once per
// sequence before marking it complete.
//
//   write_file_atomically("out/summary.json", text);
//   write_image_atomically("out/crops/00001.png", crop);       // PNG or JPEG by extension
//
//   AtomicFileWriter manifest("out/manifest.jsonl");          // streaming, for large files
//   manifest.write(line);  ...  manifest.commit();            // not committed → removed
#pragma once

#include <cstddef>
#include <filesystem>
#include <opencv2/core.hpp>
#include <span>
#include <string_view>
#include <vector>

namespace icub {

enum class FileSync {
  fsync,  // fsync before the rename: durable across power loss
  none,   // rename only: atomic for readers and against killed processes
};

class AtomicFileWriter {
 public:
  // Creates the temporary file beside `path` (the directory must exist).
  explicit AtomicFileWriter(std::filesystem::path path, FileSync sync = FileSync::fsync);
  ~AtomicFileWriter();  // removes the temporary unless commit() succeeded
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::span<const unsigned char> bytes);
  void write(std::string_view text);
  // fsync, close, rename onto the final path. After an error the temporary is gone.
  void commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temporary_path() const { return temporary_; }

 private:
  [[noreturn]] void fail(const std::string& what, int error_number);
  void discard() noexcept;

  std::filesystem::path path_;
  std::filesystem::path temporary_;
  FileSync sync_;
  int fd_ = -1;
};

void write_file_atomically(const std::filesystem::path& path, std::span<const unsigned char> bytes,
                           FileSync sync = FileSync::fsync);
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           FileSync sync = FileSync::fsync);

enum class ImageFormat { png, jpeg };

// png_compression kPngFastest: OpenCV's own speed setting (the SUB filter on every row, zlib
// level 1, run-length strategy) — still lossless, faster than level 1 with libpng's adaptive
// filters and slightly smaller (docs/tuning.md#png-setting).
inline constexpr int kPngFastest = -1;

struct ImageWriteOptions {
  int png_compression = 1;  // 0–9 or kPngFastest; 1 is fast and lossless (all PNG is lossless)
  int jpeg_quality = 95;    // 0–100
  FileSync sync = FileSync::fsync;  // the dataset writer uses none and syncs per sequence
  void check() const;               // throws icub::Error naming the bad field
};

// PNG for ".png", JPEG for ".jpg"/".jpeg" (case-insensitive); anything else is an icub::Error.
ImageFormat image_format_for(const std::filesystem::path& path);

// Encodes an 8-bit grey/BGR/BGRA image (or 16-bit for PNG). Throws icub::Error on failure.
std::vector<unsigned char> encode_image(const cv::Mat& image, ImageFormat format,
                                        const ImageWriteOptions& options = {});

void write_image_atomically(const std::filesystem::path& path, const cv::Mat& image,
                            const ImageWriteOptions& options = {});
// The same in a given format, whatever the extension (plots and pictures named by the user).
void write_image_atomically(const std::filesystem::path& path, const cv::Mat& image,
                            ImageFormat format, const ImageWriteOptions& options = {});

}  // namespace icub
