// Procedural textures — seeded PNG images drawn with OpenCV, for the catalogue objects' 2-D
// textures (mapped through the meshes' uv coordinates, MuJoCo 2.2 `type="2d"` textures).
//
// A TextureSpec names a pattern, up to three colours, a scale (repeats across the image), an
// angle, printed text and a seed. The same spec gives the same bytes (cv::imencode of a
// deterministic image; all randomness from std::mt19937_64 seeded with `seed`). Patterns:
//   solid     the base colour with a faint seeded grain (so surfaces are not featureless)
//   stripes   bands of base/secondary `scale` per image, rotated by `angle`
//   checks    a `scale` × `scale` checkerboard
//   dots      seeded discs of secondary/accent colour on the base
//   gradient  base at the bottom to secondary at the top (v), plus grain
//   noise     smoothed seeded noise blending base and secondary (sponge, fruit skin)
//   label     base with a secondary band across the middle carrying `text` in the accent colour
//             and a logo (a ring and a star-like polygon), like a product label or a book cover
//   product   a seeded product label: a brand glyph and `text` (a made-up word when empty), a
//             band in the secondary colour with a tag line, small print lines and a barcode; a
//             wide (wrapped) image gets a back panel with the barcode and more small print
// Colours are linear RGB in [0, 1].
//
//   TextureSpec spec{.pattern = Pattern::label, .base = {1, 1, 1}, .text = "AQUA", .seed = 7};
//   cv::Mat bgr = make_texture(spec);   // CV_8UC3, rows top first
//   std::string png = encode_png(bgr);  // bytes for VirtualFiles / MjcfFragment::files
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

namespace icub::sim {

struct Colour {
  double r = 0.5;
  double g = 0.5;
  double b = 0.5;
};

enum class Pattern { solid, stripes, checks, dots, gradient, noise, label, product };

// "solid", "stripes", ... ; parse_pattern throws icub::Error (field "pattern") on unknown names.
const char* pattern_name(Pattern pattern);
Pattern parse_pattern(const std::string& name);

struct TextureSpec {
  Pattern pattern = Pattern::solid;
  Colour base{0.8, 0.8, 0.8};       // background colour
  Colour secondary{0.2, 0.2, 0.6};  // stripes, checks, dots, band of the label, gradient top
  Colour accent{0.9, 0.1, 0.1};     // text, logo, second dot colour
  double scale = 4;                 // stripes/checks per image side, dots per row, noise cells
  double angle = 0;                 // stripe rotation in degrees
  std::string text;                 // printed text (label pattern); empty = logo only
  std::uint64_t seed = 1;           // grain, dot placement, noise
  int width = 256;                  // pixels (u direction)
  int height = 256;                 // pixels (v direction)

  // Throws icub::Error naming the bad field (sizes 8..2048, scale > 0).
  void check() const;
};

// The image, CV_8UC3 (BGR as OpenCV stores it), `height` rows top first (v = 1 at row 0).
cv::Mat make_texture(const TextureSpec& spec);
// PNG bytes of an image (throws icub::Error if encoding fails).
std::string encode_png(const cv::Mat& image);

// A colour perturbed by a seeded "acquisition day" variation: hue shifted by up to
// ±hue_degrees, saturation and value scaled by up to ±relative (clamped to [0, 1]).
Colour vary_colour(const Colour& colour, std::uint64_t seed, double hue_degrees, double relative);

}  // namespace icub::sim
