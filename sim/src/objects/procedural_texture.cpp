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
#include "product_label.hpp"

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
      draw_product_label(image, spec, rng);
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
