// Image helpers shared by the recognition stages: any OpenCV image in, what the stages need out.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace icub::recognition {

// Grey single-channel float image in [0,1], from 8-bit or 16-bit or float grey, BGR or BGRA.
// Throws icub::Error (field "image") for an empty image or an unsupported type.
cv::Mat to_grey_float(const cv::Mat& image);

// Images larger than this are refused before they are decoded (docs/reliability.md): a small
// file can declare a huge image, and dense SIFT of a 4096 × 4096 one already needs ~0.5 GB.
inline constexpr std::int64_t kMaxImagePixels = 4096LL * 4096;

// The width × height a PNG, JPEG or PNM (ppm, pgm) file declares in its header, read without
// decoding; empty for another format or a header that cannot be parsed.
std::optional<cv::Size> declared_image_size(const std::string& path);

// Reads an image file (png, jpg, jpeg, ppm, pgm) as 8-bit BGR. Throws icub::Error naming the path
// when the file is missing, unreadable, empty, of another format than PNG, JPEG or PNM, larger
// than kMaxImagePixels or 256 MiB, damaged (a PNG chunk that fails its checksum or runs past the
// end, a JPEG without its end marker) or not decodable. Damage is found before decoding, so no
// decoder prints on stderr.
cv::Mat read_image(const std::string& path);

}  // namespace icub::recognition
