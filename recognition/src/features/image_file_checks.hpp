// What can be learned of an image file from its bytes without decoding it: the size its header
// declares, and whether its structure is whole. Decoders handle a damaged file badly: libpng
// prints its own line on stderr, and libjpeg fills a truncated image with grey and says nothing.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>

namespace icub::recognition::detail {

// The width × height a PNG, JPEG or PNM header declares; empty for another format or a header
// that cannot be parsed.
std::optional<cv::Size> declared_size_of(std::span<const unsigned char> bytes);

// Why the file cannot be a whole image: a PNG chunk that runs past the end or fails its CRC, a
// PNG without IEND, a JPEG without its end-of-image marker. Empty when nothing is wrong (or the
// format is not one of these).
std::optional<std::string> damage_of(std::span<const unsigned char> bytes);

// The number of scans (start-of-scan segments) of a JPEG, 0 for another format. libjpeg runs over
// the whole image once per scan of a progressive file, so a small file with hundreds of scans of
// a large image takes minutes to decode.
int jpeg_scan_count(std::span<const unsigned char> bytes);

}  // namespace icub::recognition::detail
