#include "product_label.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace icub::sim {
namespace {

cv::Scalar bgr(const Colour& c) {
  auto q = [](double x) { return std::clamp(x, 0.0, 1.0) * 255.0; };
  return {q(c.b), q(c.g), q(c.r)};
}

// A brand glyph from the seed: a disc, ring, triangle, diamond, leaf, sun or the word's initial
// in a badge.
void draw_glyph(cv::Mat& image, cv::Point c, int r, const TextureSpec& s, std::mt19937_64& rng) {
  const cv::Scalar ink = bgr(s.accent);
  const cv::Scalar paper = bgr(s.base);
  auto polygon = [&](int corners, double spin, double radius) {
    std::vector<cv::Point> p;
    for (int k = 0; k < corners; ++k) {
      const double a = spin + 2 * std::numbers::pi * k / corners;
      p.emplace_back(c.x + static_cast<int>(radius * std::sin(a)),
                     c.y - static_cast<int>(radius * std::cos(a)));
    }
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{p}, ink, cv::LINE_AA);
  };
  switch (std::uniform_int_distribution<int>(0, 6)(rng)) {
    case 0:
      cv::circle(image, c, r, ink, cv::FILLED, cv::LINE_AA);
      cv::circle(image, c + cv::Point(r / 3, -r / 3), r / 2, paper, cv::FILLED, cv::LINE_AA);
      break;
    case 1:
      cv::circle(image, c, r, ink, std::max(2, r / 4), cv::LINE_AA);
      cv::circle(image, c, r / 3, ink, cv::FILLED, cv::LINE_AA);
      break;
    case 2:
      polygon(3, 0, r);
      break;
    case 3:
      polygon(4, 0, r);
      polygon(4, 0, r / 2.0);
      cv::circle(image, c, r / 4, paper, cv::FILLED, cv::LINE_AA);
      break;
    case 4:
      cv::ellipse(image, c, cv::Size(r, r / 2), -35, 0, 360, ink, cv::FILLED, cv::LINE_AA);
      cv::line(image, c - cv::Point(r, -r / 2), c + cv::Point(r / 2, -r / 4), paper, 2,
               cv::LINE_AA);
      break;
    case 5:
      cv::circle(image, c, r / 2, ink, cv::FILLED, cv::LINE_AA);
      for (int k = 0; k < 8; ++k) {
        const double a = std::numbers::pi * k / 4;
        cv::line(
            image,
            c + cv::Point(static_cast<int>(0.65 * r * std::cos(a)),
                          static_cast<int>(0.65 * r * std::sin(a))),
            c + cv::Point(static_cast<int>(r * std::cos(a)), static_cast<int>(r * std::sin(a))),
            ink, std::max(2, r / 8), cv::LINE_AA);
      }
      break;
    default: {
      cv::circle(image, c, r, ink, cv::FILLED, cv::LINE_AA);
      const std::string initial = s.text.empty() ? "Q" : s.text.substr(0, 1);
      const double fs = r / 14.0;
      const int th = std::max(1, r / 6);
      const cv::Size size = cv::getTextSize(initial, cv::FONT_HERSHEY_TRIPLEX, fs, th, nullptr);
      cv::putText(image, initial, c + cv::Point(-size.width / 2, size.height / 2),
                  cv::FONT_HERSHEY_TRIPLEX, fs, paper, th, cv::LINE_AA);
    }
  }
}

// Text fitted into a box (left-aligned at `origin` = the box's top-left corner).
void fitted_text(cv::Mat& image, const std::string& text, cv::Rect box, int font,
                 const cv::Scalar& colour, int thickness) {
  if (text.empty() || box.width < 4 || box.height < 4) return;
  const cv::Size unit = cv::getTextSize(text, font, 1.0, thickness, nullptr);
  const double fs = std::min(static_cast<double>(box.width) / unit.width,
                             static_cast<double>(box.height) / unit.height);
  cv::putText(image, text, cv::Point(box.x, box.y + static_cast<int>(unit.height * fs)), font, fs,
              colour, thickness, cv::LINE_AA);
}

// A made-up word of `letters` letters, consonant-vowel alternating, from the seed.
std::string pseudo_word(std::mt19937_64& rng, int letters) {
  static const char consonants[] = "BCDFGKLMNPRSTVZ";
  static const char vowels[] = "AEIOU";
  std::string out;
  const bool vowel_first = std::bernoulli_distribution(0.3)(rng);
  for (int k = 0; k < letters; ++k) {
    const bool vowel = (k % 2 == 0) == vowel_first;
    out += vowel ? vowels[std::uniform_int_distribution<int>(0, 4)(rng)]
                 : consonants[std::uniform_int_distribution<int>(0, 14)(rng)];
  }
  return out;
}

// A product label: a glyph and the brand word, a band with a tag line, small print lines and,
// on wrapped (wide) images, a back panel with a barcode; every element placed from the seed.
}  // namespace

void draw_product_label(cv::Mat& image, const TextureSpec& s, std::mt19937_64& rng) {
  const bool wide = image.cols >= 2 * image.rows;
  const int panel = wide ? image.cols / 2 : image.cols;  // the front panel
  const int H = image.rows;
  std::uniform_real_distribution<double> u(0, 1);
  const cv::Scalar ink = bgr(s.accent);
  const cv::Scalar band = bgr(s.secondary);
  const int band_top = static_cast<int>(H * (0.52 + 0.12 * u(rng)));
  const int band_h = static_cast<int>(H * (0.1 + 0.08 * u(rng)));
  cv::rectangle(image, cv::Rect(0, band_top, image.cols, band_h), band, cv::FILLED);
  const int glyph_r = static_cast<int>(H * (0.08 + 0.05 * u(rng)));
  const bool glyph_left = std::bernoulli_distribution(0.5)(rng);
  const int margin = panel / 12;
  const int brand_y = static_cast<int>(H * 0.18);
  const int glyph_x = glyph_left ? margin + glyph_r : panel - margin - glyph_r;
  draw_glyph(image, cv::Point(glyph_x, brand_y + glyph_r), glyph_r, s, rng);
  const int text_x0 = glyph_left ? glyph_x + glyph_r + margin / 2 : margin;
  const int text_w = panel - 2 * margin - 2 * glyph_r - margin / 2;
  const int fonts[] = {cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_TRIPLEX, cv::FONT_HERSHEY_COMPLEX,
                       cv::FONT_HERSHEY_SIMPLEX};
  const int font = fonts[std::uniform_int_distribution<int>(0, 3)(rng)];
  const std::string brand = s.text.empty() ? pseudo_word(rng, 5) : s.text;
  fitted_text(image, brand, cv::Rect(text_x0, brand_y, text_w, 2 * glyph_r), font, ink,
              std::max(1, H / 80));
  // The tag line in the band, in the base colour.
  const std::string tag = pseudo_word(rng, 4) + " " + pseudo_word(rng, 6);
  fitted_text(image, tag,
              cv::Rect(margin, band_top + band_h / 5, panel - 2 * margin, 3 * band_h / 5),
              cv::FONT_HERSHEY_SIMPLEX, bgr(s.base), 1);
  // Small print: a few lines of grey-ish words under the band.
  const cv::Scalar print = bgr(s.accent) * 0.6 + band * 0.4;
  const int lines = 2 + static_cast<int>(3 * u(rng));
  const int line_h = std::max(5, H / 28);
  for (int k = 0; k < lines; ++k) {
    const int y = band_top + band_h + line_h / 2 + k * (line_h * 3 / 2);
    if (y + line_h >= H) break;
    std::string line;
    for (int w = 0; w < 3 + k % 2; ++w) line += pseudo_word(rng, 3 + w % 4) + " ";
    fitted_text(image, line,
                cv::Rect(margin, y, static_cast<int>(panel * (0.55 + 0.3 * u(rng))), line_h),
                cv::FONT_HERSHEY_PLAIN, print, 1);
  }
  // The barcode: on the back panel of a wrapped label, else in the bottom-right corner.
  const int code_w = wide ? panel / 3 : panel / 4;
  const int code_h = H / 6;
  const cv::Point code(wide ? panel + panel / 2 - code_w / 2 : panel - margin - code_w,
                       H - code_h - H / 12);
  cv::rectangle(image, cv::Rect(code.x - 3, code.y - 3, code_w + 6, code_h + 6),
                cv::Scalar(250, 250, 250), cv::FILLED);
  for (int x = 0; x < code_w;) {
    const int bar = 1 + static_cast<int>(3 * u(rng));
    if (u(rng) < 0.55)
      cv::rectangle(image, cv::Rect(code.x + x, code.y, std::min(bar, code_w - x), code_h),
                    cv::Scalar(15, 15, 15), cv::FILLED);
    x += bar;
  }
  if (wide) {  // the back panel also gets the brand again and a few lines of small print
    fitted_text(image, brand, cv::Rect(panel + margin, H / 8, panel / 2, H / 10), font, ink, 1);
    for (int k = 0; k < 4; ++k) {
      std::string line;
      for (int w = 0; w < 4; ++w) line += pseudo_word(rng, 2 + (w + k) % 5) + " ";
      fitted_text(image, line,
                  cv::Rect(panel + margin, H / 4 + k * line_h * 3 / 2, panel * 2 / 3, line_h),
                  cv::FONT_HERSHEY_PLAIN, print, 1);
    }
  }
}

}  // namespace icub::sim
