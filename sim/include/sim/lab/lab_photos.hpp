// Lab photos — a user's PNG/JPEG pictures hung in the lab as its posters (`generate
// --backgrounds DIR`, or `lab: {photos: DIR}` in a scene file).
//
// A directory's photos are its *.png, *.jpg and *.jpeg files (any letter case), sorted by name;
// hidden files are skipped and any other file is an error naming it, as is a missing or empty
// directory. Photos are hostile input: a file over 64 MiB, or declaring more than 50 megapixels
// or a side over 16384 px in its header, is refused before it is decoded; an unreadable one is an
// error naming the file; the rest are decoded (large JPEGs at a reduced scale) and downsized to
// at most kLabPhotoSide pixels a side, so the scene carries modest PNG textures.
//
//   for (const auto& path : icub::sim::list_lab_photos("my-photos"))
//     cv::Mat bgr = icub::sim::load_lab_photo(path);
#pragma once

#include <cstddef>
#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

namespace icub::sim {

inline constexpr int kLabPhotoSide = 512;          // px, the longer side after loading
inline constexpr std::size_t kMaxLabPhotos = 256;  // photos per directory

// Throws icub::Error naming the directory or the offending file.
std::vector<std::filesystem::path> list_lab_photos(const std::filesystem::path& directory);
// CV_8UC3 BGR, longer side ≤ max_side. Throws icub::Error naming the file.
cv::Mat load_lab_photo(const std::filesystem::path& path, int max_side = kLabPhotoSide);
// Lists and loads every photo of the directory (the check a generator makes before it starts).
void check_lab_photos(const std::filesystem::path& directory);

}  // namespace icub::sim
