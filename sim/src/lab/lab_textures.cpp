// Procedural textures of the lab props (lab_textures.hpp).
#include "lab/lab_textures.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace icub::sim::detail {
namespace {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed * 0x9e3779b97f4a7c15ull + 0x1ab) {}
  double uniform(double low, double high) {
    const double unit = static_cast<double>(engine_() >> 11) / 9007199254740992.0;  // [0, 1)
    return low + (high - low) * unit;
  }
  int integer(int low, int high) {  // [low, high]
    return low + static_cast<int>(engine_() % static_cast<std::uint64_t>(high - low + 1));
  }
  cv::Scalar colour(double low = 0.0, double high = 255.0) {
    return {uniform(low, high), uniform(low, high), uniform(low, high)};
  }

 private:
  std::mt19937_64 engine_;
};

// Lines of "text": short bars of glyph height, like code or prose seen from a few metres.
void text_lines(cv::Mat& image, cv::Rect area, int line_height, const cv::Scalar& colour,
                Random& random, bool indent) {
  int level = 0;
  for (int y = area.y + line_height; y < area.y + area.height - 2; y += line_height) {
    if (indent) level = std::clamp(level + random.integer(-1, 1), 0, 4);
    int x = area.x + 4 + level * 8;
    const int words = random.integer(1, 6);
    for (int w = 0; w < words && x < area.x + area.width - 10; ++w) {
      const int length = random.integer(8, 34);
      const int end = std::min(x + length, area.x + area.width - 4);
      const cv::Scalar c = indent && random.uniform(0, 1) < 0.35 ? random.colour(120, 255) : colour;
      cv::rectangle(image, {x, y - line_height / 2}, {end, y - 1}, c, cv::FILLED);
      x = end + random.integer(4, 8);
    }
  }
}

cv::Mat desktop(Random& random) {
  cv::Mat image(160, 256, CV_8UC3);
  const cv::Scalar top = random.colour(40, 160), bottom = random.colour(10, 90);
  for (int y = 0; y < image.rows; ++y) {
    const double t = y / double(image.rows - 1);
    image.row(y).setTo(top * (1.0 - t) + bottom * t);
  }
  for (int i = 0; i < 5; ++i)  // desktop icons
    cv::rectangle(image, cv::Rect(6, 8 + 22 * i, 14, 14), random.colour(120, 255), cv::FILLED);
  const int windows = random.integer(1, 3);
  for (int w = 0; w < windows; ++w) {
    const cv::Rect frame(random.integer(30, 120), random.integer(10, 60), random.integer(90, 130),
                         random.integer(60, 90));
    cv::rectangle(image, frame, cv::Scalar(235, 235, 235), cv::FILLED);
    cv::rectangle(image, cv::Rect(frame.x, frame.y, frame.width, 8), random.colour(60, 200),
                  cv::FILLED);
    text_lines(image, cv::Rect(frame.x, frame.y + 8, frame.width, frame.height - 8), 7,
               cv::Scalar(90, 90, 90), random, false);
  }
  cv::rectangle(image, cv::Rect(0, 150, 256, 10), cv::Scalar(40, 40, 40), cv::FILLED);  // task bar
  return image;
}

cv::Mat code(Random& random) {
  cv::Mat image(160, 256, CV_8UC3, random.colour(20, 45));
  cv::rectangle(image, cv::Rect(0, 0, 48, 160), cv::Scalar(50, 50, 50), cv::FILLED);  // file tree
  text_lines(image, cv::Rect(0, 0, 48, 160), 8, cv::Scalar(150, 150, 150), random, false);
  text_lines(image, cv::Rect(52, 0, 204, 160), 6, cv::Scalar(200, 200, 200), random, true);
  return image;
}

cv::Mat plot(Random& random) {
  cv::Mat image(160, 256, CV_8UC3, cv::Scalar(250, 250, 250));
  const cv::Point origin(24, 140);
  cv::line(image, origin, {24, 10}, cv::Scalar(0, 0, 0), 1);
  cv::line(image, origin, {248, 140}, cv::Scalar(0, 0, 0), 1);
  const int curves = random.integer(1, 3);
  for (int c = 0; c < curves; ++c) {
    const cv::Scalar colour = random.colour(0, 220);
    const double rate = random.uniform(0.01, 0.05), level = random.uniform(20, 110);
    std::vector<cv::Point> points;
    for (int x = 0; x <= 220; x += 4) {
      const double y = level * (1.0 - std::exp(-rate * x)) + random.uniform(-4, 4);
      points.emplace_back(origin.x + x, origin.y - static_cast<int>(y));
    }
    cv::polylines(image, points, false, colour, 2, cv::LINE_AA);
  }
  return image;
}

}  // namespace

cv::Mat screen_texture(LabScreen screen, std::uint64_t seed) {
  Random random(seed);
  switch (screen) {
    case LabScreen::code:
      return code(random);
    case LabScreen::plot:
      return plot(random);
    default:
      return desktop(random);
  }
}

cv::Mat poster_texture(std::uint64_t seed, double aspect) {
  Random random(seed);
  const int height = 256;
  const int width = std::clamp(static_cast<int>(std::lround(height * aspect)), 16, 256);
  cv::Mat image(height, width, CV_8UC3, random.colour(150, 255));
  if (random.uniform(0, 1) < 0.5) {
    // A conference poster: a title bar, columns of text and a few figures.
    cv::rectangle(image, cv::Rect(0, 0, width, height / 7), random.colour(20, 160), cv::FILLED);
    const int columns = 2;
    for (int c = 0; c < columns; ++c) {
      const cv::Rect column(c * width / columns + 3, height / 7 + 4, width / columns - 6,
                            height - height / 7 - 8);
      text_lines(image, column, 6, cv::Scalar(60, 60, 60), random, false);
      const cv::Rect figure(column.x + 2, column.y + random.integer(10, column.height / 2),
                            column.width - 4, column.height / 4);
      cv::rectangle(image, figure, random.colour(40, 255), cv::FILLED);
    }
  } else {
    // Art: overlapping discs and bands of colour on a tinted ground.
    for (int i = 0; i < 12; ++i) {
      const cv::Point centre(random.integer(0, width), random.integer(0, height));
      if (random.uniform(0, 1) < 0.5)
        cv::circle(image, centre, random.integer(10, width / 2), random.colour(), cv::FILLED,
                   cv::LINE_AA);
      else
        cv::line(image, centre, {random.integer(0, width), random.integer(0, height)},
                 random.colour(), random.integer(4, 18), cv::LINE_AA);
    }
  }
  return image;
}

cv::Mat whiteboard_texture(std::uint64_t seed) {
  Random random(seed);
  cv::Mat image(160, 256, CV_8UC3, cv::Scalar(242, 244, 244));
  const cv::Scalar markers[] = {{40, 40, 40}, {200, 60, 20}, {30, 40, 200}, {40, 150, 40}};
  const int strokes = random.integer(6, 14);
  for (int s = 0; s < strokes; ++s) {
    const cv::Scalar colour = markers[random.integer(0, 3)];
    cv::Point p(random.integer(10, 230), random.integer(10, 150));
    std::vector<cv::Point> line{p};
    for (int k = 0; k < random.integer(3, 9); ++k) {
      p += cv::Point(random.integer(2, 14), random.integer(-8, 8));
      line.push_back(p);
    }
    cv::polylines(image, line, false, colour, 2, cv::LINE_AA);
  }
  if (random.uniform(0, 1) < 0.7)  // a boxed diagram
    cv::rectangle(image, cv::Rect(random.integer(20, 160), random.integer(20, 90), 60, 40),
                  markers[random.integer(0, 3)], 2);
  return image;
}

cv::Mat window_texture(std::uint64_t seed) {
  Random random(seed);
  cv::Mat image(192, 256, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {  // sky: light blue to white at the horizon
    const double t = y / double(image.rows - 1);
    image.row(y).setTo(cv::Scalar(250, 235, 205) * (1.0 - t) + cv::Scalar(250, 250, 245) * t);
  }
  for (int b = 0; b < 6; ++b) {  // buildings on the far side
    const int x = random.integer(-20, 236), w = random.integer(30, 70), h = random.integer(30, 90);
    cv::rectangle(image, cv::Rect(x, 192 - h, w, h), random.colour(160, 230), cv::FILLED);
  }
  for (int t = 0; t < 4; ++t)  // trees
    cv::circle(
        image, {random.integer(0, 256), random.integer(130, 180)}, random.integer(14, 30),
        cv::Scalar(random.uniform(60, 110), random.uniform(130, 170), random.uniform(60, 100)),
        cv::FILLED, cv::LINE_AA);
  return image;
}

}  // namespace icub::sim::detail
