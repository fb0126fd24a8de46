// The `product` texture pattern: a seeded product label (brand glyph and word, a band with a tag
// line, small print, a barcode; a back panel on wrapped labels). Private to sim/src/objects, drawn
// by make_texture (procedural_texture.hpp).
#pragma once

#include <opencv2/core.hpp>
#include <random>

#include "sim/objects/procedural_texture.hpp"

namespace icub::sim {

// Draws the label over `image` (already filled with the base colour) from `rng`.
void draw_product_label(cv::Mat& image, const TextureSpec& spec, std::mt19937_64& rng);

}  // namespace icub::sim
