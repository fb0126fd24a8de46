// Image files: the size a header declares is read without decoding, and an image larger than the
// limit is refused naming the file before any pixel memory is taken.
#include "recognition/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace icub::recognition {
namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("icub_twin_image_" + name)).string();
}

// A PNG that is only a signature and an IHDR chunk declaring width × height (a few bytes on
// disk, however large the image it claims).
void write_png_header(const std::string& path, std::uint32_t width, std::uint32_t height) {
  std::string bytes = "\x89PNG\r\n\x1a\n";
  const auto u32 = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) bytes += static_cast<char>(v >> shift & 0xFF);
  };
  u32(13);
  bytes += "IHDR";
  u32(width);
  u32(height);
  bytes += std::string("\x08\x02\x00\x00\x00", 5);
  u32(0);  // CRC: never checked, the file is refused before decoding
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(DeclaredImageSize, MatchesTheDecodedSizeForPngJpegAndPnm) {
  const cv::Mat image(37, 53, CV_8UC3, cv::Scalar(10, 200, 30));
  for (const char* extension : {".png", ".jpg", ".ppm"}) {
    const std::string path = temp_file(std::string("small") + extension);
    ASSERT_TRUE(cv::imwrite(path, image));
    const auto size = declared_image_size(path);
    ASSERT_TRUE(size.has_value()) << extension;
    EXPECT_EQ(*size, cv::Size(53, 37)) << extension;
    EXPECT_EQ(read_image(path).size(), cv::Size(53, 37));
    std::filesystem::remove(path);
  }
}

TEST(DeclaredImageSize, UnknownOrTruncatedHeadersDeclareNothing) {
  const std::string path = temp_file("not-an-image.png");
  std::ofstream(path) << "hello";
  EXPECT_FALSE(declared_image_size(path).has_value());
  EXPECT_FALSE(declared_image_size(temp_file("missing.png")).has_value());
  std::filesystem::remove(path);
}

TEST(ReadImage, AHugeDeclaredImageIsRefusedBeforeDecoding) {
  const std::string path = temp_file("huge.png");
  write_png_header(path, 20000, 20000);
  EXPECT_LT(std::filesystem::file_size(path), 100u);
  try {
    read_image(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), path);
    EXPECT_EQ(e.message(),
              "the image declares 20000×20000 pixels; at most 16777216 (4096 × 4096) are read");
  }
  write_png_header(path, 4096, 4096);  // at the limit: passes the size check, fails the next one
  try {
    read_image(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(), "the PNG is damaged: chunk IHDR at byte 8 fails its checksum");
  }
  std::filesystem::remove(path);
}

std::string message_of_read(const std::string& path) {
  try {
    read_image(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), path);
    return e.message();
  }
  return "no error";
}

// A damaged file is found from its structure before decoding: libpng would print its own line
// on stderr, and libjpeg decodes a truncated JPEG into a grey-filled image without a word.
TEST(ReadImage, DamagedPngAndJpegFilesAreRefusedInOurWords) {
  const cv::Mat image(40, 60, CV_8UC3, cv::Scalar(10, 200, 30));
  cv::randu(image, 0, 255);
  for (const char* extension : {".png", ".jpg"}) {
    const std::string path = temp_file(std::string("sound") + extension);
    ASSERT_TRUE(cv::imwrite(path, image));
    std::string bytes;
    {
      std::ifstream in(path, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    EXPECT_EQ(message_of_read(path), "no error") << extension;
    const bool png = std::string(extension) == ".png";

    std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() * 2 / 3);
    EXPECT_EQ(message_of_read(path).rfind(png ? "the PNG is truncated: chunk IDAT at byte "
                                              : "the JPEG is truncated: it has no end-of-image",
                                          0),
              0u)
        << message_of_read(path);

    if (png) {
      std::string flipped = bytes;
      flipped[flipped.size() / 2] ^= 0x40;
      std::ofstream(path, std::ios::binary) << flipped;
      const std::string message = message_of_read(path);
      EXPECT_EQ(message.rfind("the PNG is damaged: chunk IDAT at byte ", 0), 0u) << message;
      EXPECT_NE(message.find("fails its checksum"), std::string::npos) << message;
    } else {  // a few padding bytes after the end marker are tolerated, as decoders do
      std::ofstream(path, std::ios::binary) << bytes << std::string(16, '\0');
      EXPECT_EQ(message_of_read(path), "no error");
    }
    std::filesystem::remove(path);
  }
}

// libjpeg passes over the whole image once per scan: a progressive JPEG with its last scan
// repeated hundreds of times is a small file that takes minutes to decode, so it is refused;
// the same image with its own scans is read.
TEST(ReadImage, AJpegWithTooManyScansIsRefusedBeforeDecoding) {
  cv::Mat image(2048, 2048, CV_8UC3);
  cv::randu(image, 0, 255);
  std::vector<unsigned char> encoded;
  ASSERT_TRUE(cv::imencode(".jpg", image, encoded, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
  const std::string bytes(encoded.begin(), encoded.end());
  const std::string path = temp_file("progressive.jpg");
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(message_of_read(path), "no error");
  // The last scan runs from the last start-of-scan marker to the end-of-image marker.
  const std::size_t last_scan = bytes.rfind("\xFF\xDA");
  ASSERT_NE(last_scan, std::string::npos);
  const std::string scan = bytes.substr(last_scan, bytes.size() - 2 - last_scan);
  std::string bomb = bytes.substr(0, bytes.size() - 2);
  for (int k = 0; k < 100; ++k) bomb += scan;
  std::ofstream(path, std::ios::binary) << bomb + "\xFF\xD9";
  const std::string message = message_of_read(path);
  EXPECT_EQ(message.rfind("the JPEG has ", 0), 0u) << message;
  EXPECT_NE(message.find(" scans of 2048×2048 pixels"), std::string::npos) << message;
  std::filesystem::remove(path);
}

// The error read_image gives for a file holding `bytes`.
Error read_error(const std::string& name, const std::string& bytes) {
  const std::string path = temp_file(name);
  std::ofstream(path, std::ios::binary) << bytes;
  Error error("no error");
  try {
    read_image(path);
    ADD_FAILURE() << "no error for " << name;
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), path);
    error = e;
  }
  std::filesystem::remove(path);
  return error;
}

TEST(ReadImage, AHeaderOpenCvRefusesIsOurErrorNamingTheFile) {
  // 2,000,000 × 1 pixels passes our limit; OpenCV refuses widths over 2^20 with its exception.
  const Error wide = read_error("wide.pgm", "P5 2000000 1 255\n" + std::string(64, '\0'));
  EXPECT_NE(wide.message().find("cannot read image"), std::string::npos) << wide.message();
}

TEST(ReadImage, FilesWhoseSizeIsNotReadAreNotDecoded) {
  // OpenCV reads "9999;" as 9999, so it would allocate 3 GB for this 21-byte file; a BMP (any
  // name) has OpenCV's limit of 2^30 pixels only.
  const Error pnm = read_error("semicolon.pgm", "P5 9999; 99999 255\n\0\0");
  EXPECT_NE(pnm.message().find("not a PNG, JPEG or PNM file"), std::string::npos) << pnm.message();
  std::string bmp = "BM";
  const auto u32 = [&](std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) bmp += static_cast<char>(v >> shift & 0xFF);
  };
  for (const std::uint32_t v : {102u, 0u, 54u, 40u, 30000u, 30000u}) u32(v);
  bmp += std::string("\x01\x00\x18\x00", 4) + std::string(24, '\0') + std::string(48, '\x7f');
  const Error big = read_error("big.png", bmp);
  EXPECT_NE(big.message().find("not a PNG, JPEG or PNM file"), std::string::npos) << big.message();
}

}  // namespace
}  // namespace icub::recognition
