// Procedural textures of the lab props (private to libsim): what a monitor shows, a poster's
// art or chart, a used whiteboard, the view through a window. Drawn with OpenCV from a seed
// (std::mt19937_64): the same seed gives the same image. Images are BGR, at most 256 px a side.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "sim/lab/lab_spec.hpp"

namespace icub::sim::detail {

cv::Mat screen_texture(LabScreen screen, std::uint64_t seed);  // 256 × 160 (16:10)
cv::Mat poster_texture(std::uint64_t seed, double aspect);     // width / height = aspect
cv::Mat whiteboard_texture(std::uint64_t seed);                // 256 × 160
cv::Mat window_texture(std::uint64_t seed);                    // 256 × 192: sky, trees, houses

}  // namespace icub::sim::detail
