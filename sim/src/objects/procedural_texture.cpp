#include "sim/objects/procedural_texture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "common/error.hpp"

namespace icub::sim {
namespace {

cv::Scalar bgr(const Colour& c) {
  auto q = [](double x) { return std::clamp(x, 0.0, 1.0) * 255.0; };
  return {q(c.b), q(c.g), q(c.r)};
}

// A faint seeded grain (±4 grey levels), so even plain surfaces carry some texture for SIFT.
void add_grain(cv::Mat& image, std::mt19937_64& rng, double amplitude) {
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  for (int y = 0; y < image.rows; ++y) {
    auto* row = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.cols; ++x) {
      const double n = noise(rng);
      for (int k = 0; k < 3; ++k) row[x][k] = cv::saturate_cast<uchar>(row[x][k] + n);
    }
  }
}

void draw_stripes(cv::Mat& image, const TextureSpec& s) {
  const double angle = s.angle * std::numbers::pi / 180.0;
  const double period = image.cols / s.scale;
  for (int y = 0; y < image.rows; ++y) {
    auto* row = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.cols; ++x) {
      const double w = x * std::cos(angle) + y * std::sin(angle);
      if (std::fmod(std::fmod(w, period) + period, period) >= period / 2) {
        const cv::Scalar c = bgr(s.secondary);
        row[x] =
            cv::Vec3b(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
      }
    }
  }
}

void draw_checks(cv::Mat& image, const TextureSpec& s) {
  const int cells = std::max(1, static_cast<int>(std::lround(s.scale)));
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      if ((i + j) % 2 == 0) continue;
      const cv::Point a(i * image.cols / cells, j * image.rows / cells);
      const cv::Point b((i + 1) * image.cols / cells - 1, (j + 1) * image.rows / cells - 1);
      cv::rectangle(image, a, b, bgr(s.secondary), cv::FILLED);
    }
  }
}

void draw_dots(cv::Mat& image, const TextureSpec& s, std::mt19937_64& rng) {
  const int per_row = std::max(1, static_cast<int>(std::lround(s.scale)));
  const double cell = static_cast<double>(image.cols) / per_row;
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::uniform_real_distribution<double> radius(0.22, 0.34);
  std::bernoulli_distribution accent(0.3);
  const int rows = std::max(1, static_cast<int>(std::lround(image.rows / cell)));
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < per_row; ++i) {
      const double cx = (i + 0.5 + jitter(rng)) * cell;
      const double cy = (j + 0.5 + jitter(rng)) * image.rows / rows;
      const int r = static_cast<int>(radius(rng) * cell);
      const cv::Scalar c = accent(rng) ? bgr(s.accent) : bgr(s.secondary);
      cv::circle(image, cv::Point(static_cast<int>(cx), static_cast<int>(cy)), r, c, cv::FILLED,
                 cv::LINE_AA);
    }
  }
}

void draw_gradient(cv::Mat& image, const TextureSpec& s) {
  const cv::Scalar top = bgr(s.secondary);
  const cv::Scalar bottom = bgr(s.base);
  for (int y = 0; y < image.rows; ++y) {
    const double f = 1.0 - static_cast<double>(y) / std::max(1, image.rows - 1);  // v
    const cv::Scalar c = bottom * (1 - f) + top * f;
    image.row(y).setTo(c);
  }
}

void draw_noise(cv::Mat& image, const TextureSpec& s, std::mt19937_64& rng) {
  // Value noise: a coarse seeded grid blown up with cubic interpolation, then thresholded softly.
  const int cells = std::max(2, static_cast<int>(std::lround(s.scale)));
  cv::Mat coarse(cells, cells, CV_32F);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int y = 0; y < cells; ++y)
    for (int x = 0; x < cells; ++x) coarse.at<float>(y, x) = u(rng);
  cv::Mat field;
  cv::resize(coarse, field, image.size(), 0, 0, cv::INTER_CUBIC);
  const cv::Scalar a = bgr(s.base);
  const cv::Scalar b = bgr(s.secondary);
  for (int y = 0; y < image.rows; ++y) {
    auto* row = image.ptr<cv::Vec3b>(y);
    const float* f = field.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      const double w = std::clamp((f[x] - 0.35) / 0.3, 0.0, 1.0);
      for (int k = 0; k < 3; ++k) row[x][k] = cv::saturate_cast<uchar>(a[k] * (1 - w) + b[k] * w);
    }
  }
}

// A logo: a ring and a seeded star-like polygon, centred at `centre` with radius `r`.
void draw_logo(cv::Mat& image, cv::Point centre, int r, const TextureSpec& s,
               std::mt19937_64& rng) {
  cv::circle(image, centre, r, bgr(s.accent), std::max(2, r / 6), cv::LINE_AA);
  std::uniform_int_distribution<int> arms(3, 7);
  const int n = arms(rng);
  std::vector<cv::Point> star;
  for (int k = 0; k < 2 * n; ++k) {
    const double a = std::numbers::pi * k / n;
    const double rr = (k % 2 == 0 ? 0.75 : 0.35) * r;
    star.emplace_back(centre.x + static_cast<int>(rr * std::sin(a)),
                      centre.y - static_cast<int>(rr * std::cos(a)));
  }
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{star}, bgr(s.accent), cv::LINE_AA);
}

void draw_label(cv::Mat& image, const TextureSpec& s, std::mt19937_64& rng) {
  const int band_top = image.rows / 4;
  const int band_bottom = image.rows * 3 / 4;
  cv::rectangle(image, cv::Point(0, band_top), cv::Point(image.cols - 1, band_bottom),
                bgr(s.secondary), cv::FILLED);
  const int logo_r = (band_bottom - band_top) * 2 / 5;
  const int logo_x = image.cols / 8 + logo_r / 2;
  draw_logo(image, cv::Point(logo_x, (band_top + band_bottom) / 2), logo_r, s, rng);
  if (!s.text.empty()) {
    const int font = cv::FONT_HERSHEY_DUPLEX;
    const int thickness = std::max(1, image.rows / 64);
    const int available_w = image.cols - (logo_x + logo_r) - image.cols / 16;
    const cv::Size unit = cv::getTextSize(s.text, font, 1.0, thickness, nullptr);
    const double fit = std::min(static_cast<double>(available_w) / unit.width,
                                0.6 * (band_bottom - band_top) / unit.height);
    const cv::Size size = cv::getTextSize(s.text, font, fit, thickness, nullptr);
    const cv::Point origin(logo_x + logo_r + (available_w - size.width) / 2 + image.cols / 32,
                           (band_top + band_bottom + size.height) / 2);
    cv::putText(image, s.text, origin, font, fit, bgr(s.accent), thickness, cv::LINE_AA);
  }
  // Thin rules above and below the band, in the accent colour.
  cv::line(image, cv::Point(0, band_top), cv::Point(image.cols - 1, band_top), bgr(s.accent), 2);
  cv::line(image, cv::Point(0, band_bottom), cv::Point(image.cols - 1, band_bottom), bgr(s.accent),
           2);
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
void draw_product(cv::Mat& image, const TextureSpec& s, std::mt19937_64& rng) {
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

}  // namespace

const char* pattern_name(Pattern pattern) {
  switch (pattern) {
    case Pattern::solid:
      return "solid";
    case Pattern::stripes:
      return "stripes";
    case Pattern::checks:
      return "checks";
    case Pattern::dots:
      return "dots";
    case Pattern::gradient:
      return "gradient";
    case Pattern::noise:
      return "noise";
    case Pattern::label:
      return "label";
    case Pattern::product:
      return "product";
  }
  return "solid";
}

Pattern parse_pattern(const std::string& name) {
  for (Pattern p : {Pattern::solid, Pattern::stripes, Pattern::checks, Pattern::dots,
                    Pattern::gradient, Pattern::noise, Pattern::label, Pattern::product}) {
    if (name == pattern_name(p)) return p;
  }
  throw Error("unknown pattern '" + name +
              "' (solid, stripes, checks, dots, gradient, noise, label, product)")
      .field("pattern");
}

void TextureSpec::check() const {
  if (width < 8 || width > 2048) throw Error("width must be in 8..2048").field("texture.width");
  if (height < 8 || height > 2048) throw Error("height must be in 8..2048").field("texture.height");
  if (!(scale > 0) || scale > 512) throw Error("scale must be in (0, 512]").field("texture.scale");
}

cv::Mat make_texture(const TextureSpec& spec) {
  spec.check();
  std::mt19937_64 rng(spec.seed);
  cv::Mat image(spec.height, spec.width, CV_8UC3, bgr(spec.base));
  switch (spec.pattern) {
    case Pattern::solid:
      break;
    case Pattern::stripes:
      draw_stripes(image, spec);
      break;
    case Pattern::checks:
      draw_checks(image, spec);
      break;
    case Pattern::dots:
      draw_dots(image, spec, rng);
      break;
    case Pattern::gradient:
      draw_gradient(image, spec);
      break;
    case Pattern::noise:
      draw_noise(image, spec, rng);
      break;
    case Pattern::label:
      draw_label(image, spec, rng);
      break;
    case Pattern::product:
      draw_product(image, spec, rng);
      break;
  }
  add_grain(image, rng, 5.0);
  return image;
}

std::string encode_png(const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (image.empty() || !cv::imencode(".png", image, bytes))
    throw Error("PNG encoding failed").field("texture");
  return {bytes.begin(), bytes.end()};
}

Colour vary_colour(const Colour& colour, std::uint64_t seed, double hue_degrees, double relative) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  cv::Mat3f pixel(1, 1,
                  cv::Vec3f(static_cast<float>(colour.b), static_cast<float>(colour.g),
                            static_cast<float>(colour.r)));
  cv::Mat3f hsv;
  cv::cvtColor(pixel, hsv, cv::COLOR_BGR2HSV);  // H in degrees, S and V in [0, 1]
  cv::Vec3f& p = hsv(0, 0);
  p[0] = static_cast<float>(std::fmod(p[0] + hue_degrees * unit(rng) + 360.0, 360.0));
  p[1] = static_cast<float>(std::clamp(p[1] * (1 + relative * unit(rng)), 0.0, 1.0));
  p[2] = static_cast<float>(std::clamp(p[2] * (1 + relative * unit(rng)), 0.0, 1.0));
  cv::cvtColor(hsv, pixel, cv::COLOR_HSV2BGR);
  const cv::Vec3f out = pixel(0, 0);
  return {out[2], out[1], out[0]};
}

}  // namespace icub::sim
