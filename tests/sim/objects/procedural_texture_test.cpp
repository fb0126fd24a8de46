// Tests of the procedural textures: deterministic by seed (same spec → same PNG bytes), each
// pattern has the pixel statistics it promises, catalogue instances of a category look different,
// variation colours stay close, bad specs are errors naming the field.
#include "sim/objects/procedural_texture.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {
namespace {

const Colour kRed{0.9, 0.1, 0.1};
const Colour kWhite{1, 1, 1};
const Colour kBlue{0.1, 0.2, 0.8};

// Fraction of pixels within `tolerance` (per channel, 0..255) of a colour.
double fraction_near(const cv::Mat& bgr, const Colour& c, double tolerance = 30) {
  const cv::Scalar target(c.b * 255, c.g * 255, c.r * 255);
  cv::Mat mask;
  cv::inRange(bgr, target - cv::Scalar::all(tolerance), target + cv::Scalar::all(tolerance), mask);
  return cv::countNonZero(mask) / static_cast<double>(bgr.total());
}

TEST(ProceduralTexture, SameSeedSameBytesOtherSeedOtherBytes) {
  for (Pattern p : {Pattern::solid, Pattern::stripes, Pattern::checks, Pattern::dots,
                    Pattern::gradient, Pattern::noise, Pattern::label, Pattern::product}) {
    SCOPED_TRACE(pattern_name(p));
    TextureSpec spec{.pattern = p,
                     .base = kWhite,
                     .secondary = kBlue,
                     .accent = kRed,
                     .text = "ICUB",
                     .seed = 5,
                     .width = 128,
                     .height = 64};
    const std::string a = encode_png(make_texture(spec));
    EXPECT_EQ(a, encode_png(make_texture(spec)));
    spec.seed = 6;
    EXPECT_NE(a, encode_png(make_texture(spec)));
    const cv::Mat decoded = cv::imdecode(std::vector<uchar>(a.begin(), a.end()), cv::IMREAD_COLOR);
    EXPECT_EQ(decoded.cols, 128);
    EXPECT_EQ(decoded.rows, 64);
    spec.seed = 5;
    EXPECT_EQ(cv::norm(decoded, make_texture(spec), cv::NORM_INF), 0.0);  // lossless round trip
  }
}

// Mean absolute difference per channel of two images with the grain smoothed away.
double layout_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat sa, sb;
  cv::blur(a, sa, cv::Size(7, 7));
  cv::blur(b, sb, cv::Size(7, 7));
  return cv::norm(sa, sb, cv::NORM_L1) / static_cast<double>(a.total() * 3);
}

TEST(ProceduralTexture, ProductLabelsCarryWordsLogoAndBarcodeThatDifferBySeed) {
  const TextureSpec spec{.pattern = Pattern::product,
                         .base = {0.95, 0.9, 0.8},
                         .secondary = kBlue,
                         .accent = kRed,
                         .text = "FIZZ",
                         .seed = 3,
                         .width = 512,
                         .height = 256};
  const cv::Mat label = make_texture(spec);
  EXPECT_EQ(encode_png(label), encode_png(make_texture(spec)));
  // A wrapped label's back panel has a barcode: black bars on white in the bottom rows.
  const cv::Mat code = label(cv::Rect(256 + 64, 256 - 256 / 6 - 256 / 12, 128, 256 / 6));
  cv::Mat grey;
  cv::cvtColor(code, grey, cv::COLOR_BGR2GRAY);
  const double dark = cv::countNonZero(grey < 40) / static_cast<double>(grey.total());
  const double light = cv::countNonZero(grey > 215) / static_cast<double>(grey.total());
  EXPECT_GT(dark, 0.2);
  EXPECT_GT(light, 0.2);
  // The brand word in the accent colour, the band in the secondary colour.
  EXPECT_GT(fraction_near(label, kRed, 40), 0.005);
  EXPECT_GT(fraction_near(label, kBlue, 40), 0.05);
  // Another word or another seed (glyph, layout, small print, bars) changes the label itself,
  // not only its grain.
  TextureSpec other_word = spec;
  other_word.text = "COLA";
  EXPECT_GT(layout_difference(label, make_texture(other_word)), 0.3);
  std::vector<cv::Mat> labels;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    TextureSpec s = spec;
    s.seed = seed;
    labels.push_back(make_texture(s));
    for (std::size_t k = 0; k + 1 < labels.size(); ++k)
      EXPECT_GT(layout_difference(labels[k], labels.back()), 1.0) << k + 1 << " vs " << seed;
  }
  // A square (unwrapped) label keeps its barcode on the front, in the bottom-right corner.
  TextureSpec square = spec;
  square.width = 256;
  const cv::Mat front = make_texture(square);
  cv::cvtColor(front(cv::Rect(256 - 256 / 12 - 64, 256 - 256 / 6 - 256 / 12, 64, 256 / 6)), grey,
               cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey < 40) / static_cast<double>(grey.total()), 0.2);
}

TEST(ProceduralTexture, PatternsHaveTheirPixelStatistics) {
  const TextureSpec base{.base = kWhite, .secondary = kBlue, .accent = kRed, .text = "ICUB"};

  TextureSpec solid = base;
  const cv::Mat s = make_texture(solid);
  cv::Scalar mean, stddev;
  cv::meanStdDev(s, mean, stddev);
  EXPECT_NEAR(mean[2], 255 * kWhite.r, 4);
  EXPECT_LT(stddev[0], 5);  // only the faint grain
  EXPECT_GT(stddev[0], 0.5);

  for (Pattern p : {Pattern::stripes, Pattern::checks}) {
    SCOPED_TRACE(pattern_name(p));
    TextureSpec t = base;
    t.pattern = p;
    const cv::Mat image = make_texture(t);
    EXPECT_NEAR(fraction_near(image, kWhite), 0.5, 0.06);
    EXPECT_NEAR(fraction_near(image, kBlue), 0.5, 0.06);
  }

  TextureSpec dots = base;
  dots.pattern = Pattern::dots;
  dots.scale = 8;
  const cv::Mat d = make_texture(dots);
  EXPECT_GT(fraction_near(d, kBlue) + fraction_near(d, kRed), 0.1);
  EXPECT_GT(fraction_near(d, kWhite), 0.4);

  TextureSpec gradient = base;
  gradient.pattern = Pattern::gradient;
  const cv::Mat g = make_texture(gradient);
  const cv::Scalar top = cv::mean(g.rowRange(0, 8));
  const cv::Scalar bottom = cv::mean(g.rowRange(g.rows - 8, g.rows));
  EXPECT_NEAR(top[0], 255 * kBlue.b, 8);      // v = 1 (row 0) is the secondary colour
  EXPECT_NEAR(bottom[2], 255 * kWhite.r, 8);  // v = 0 the base colour

  TextureSpec noise = base;
  noise.pattern = Pattern::noise;
  noise.scale = 8;
  const cv::Mat n = make_texture(noise);
  EXPECT_GT(fraction_near(n, kWhite), 0.15);
  EXPECT_GT(fraction_near(n, kBlue), 0.15);

  TextureSpec label = base;
  label.pattern = Pattern::label;
  const cv::Mat l = make_texture(label);
  const cv::Mat band = l.rowRange(l.rows / 4 + 4, l.rows * 3 / 4 - 4);
  EXPECT_GT(fraction_near(band, kBlue), 0.4);  // the band
  EXPECT_GT(fraction_near(band, kRed), 0.03);  // the text and logo printed on it
  EXPECT_GT(fraction_near(l.rowRange(0, l.rows / 4 - 2), kWhite), 0.9);
  TextureSpec blank = label;
  blank.text.clear();
  EXPECT_LT(fraction_near(make_texture(blank).rowRange(l.rows / 4 + 4, l.rows * 3 / 4 - 4), kRed),
            fraction_near(band, kRed));  // the text adds ink
}

TEST(ProceduralTexture, CatalogueInstancesOfACategoryLookDifferent) {
  const ObjectCatalogue& catalogue = ObjectCatalogue::builtin();
  for (const std::string& category : catalogue.categories("categorization")) {
    const auto members = catalogue.in_category(category, "categorization");
    std::vector<cv::Vec6d> stats;
    for (const ObjectSpec* o : members) {
      TextureSpec t = o->texture;
      t.width = t.height = 64;
      cv::Scalar mean, stddev;
      cv::meanStdDev(make_texture(t), mean, stddev);
      stats.emplace_back(mean[0], mean[1], mean[2], stddev[0], stddev[1], stddev[2]);
    }
    for (std::size_t i = 0; i < stats.size(); ++i) {
      for (std::size_t j = i + 1; j < stats.size(); ++j) {
        EXPECT_GT(cv::norm(stats[i] - stats[j], cv::NORM_L1), 30.0)
            << members[i]->name << " vs " << members[j]->name;
      }
    }
  }
}

TEST(ProceduralTexture, VariedColoursAreDeterministicAndClose) {
  const Colour c{0.8, 0.4, 0.2};
  const Colour a = vary_colour(c, 3, 6, 0.1);
  const Colour b = vary_colour(c, 3, 6, 0.1);
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.b, b.b);
  const Colour other = vary_colour(c, 4, 6, 0.1);
  EXPECT_NE(a.r + a.g + a.b, other.r + other.g + other.b);
  for (std::uint64_t seed = 1; seed < 50; ++seed) {
    const Colour v = vary_colour(c, seed, 6, 0.1);
    EXPECT_NEAR(v.r, c.r, 0.15);
    EXPECT_NEAR(v.g, c.g, 0.15);
    EXPECT_NEAR(v.b, c.b, 0.15);
    EXPECT_GE(std::min({v.r, v.g, v.b}), 0.0);
    EXPECT_LE(std::max({v.r, v.g, v.b}), 1.0);
  }
  const Colour same = vary_colour(c, 9, 0, 0);
  EXPECT_NEAR(same.r, c.r, 1e-6);
  EXPECT_NEAR(same.b, c.b, 1e-6);
}

TEST(ProceduralTexture, BadSpecsAreErrorsNamingTheField) {
  TextureSpec t;
  t.width = 4;
  try {
    make_texture(t);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "texture.width");
  }
  t = {};
  t.scale = 0;
  EXPECT_THROW(t.check(), Error);
  EXPECT_THROW(parse_pattern("zigzag"), Error);
  EXPECT_EQ(parse_pattern("label"), Pattern::label);
  EXPECT_THROW(encode_png(cv::Mat()), Error);
}

}  // namespace
}  // namespace icub::sim
