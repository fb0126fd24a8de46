// Line plots, histograms and the run timeline for the scenario reports (report_plots.hpp).
#include "scenarios/report_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <set>

#include "common/error.hpp"
#include "report/report_format.hpp"

namespace icub::scenarios {
namespace {

constexpr int kLeft = 64, kRight = 16, kTop = 30, kBottom = 44;
const auto kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kBlack(0, 0, 0), kGrey(170, 170, 170), kWhite(255, 255, 255);

const cv::Scalar kPalette[] = {{200, 90, 30},  {40, 150, 40},  {40, 60, 210}, {170, 50, 170},
                               {30, 160, 200}, {120, 120, 20}, {90, 40, 140}, {0, 120, 255},
                               {140, 140, 60}, {60, 200, 120}};

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale = 0.42) {
  cv::putText(image, detail::ascii(s), at, kFont, scale, kBlack, 1, cv::LINE_AA);
}

void check_size(const PlotOptions& options) {
  if (options.width < 200) throw Error("plot width must be at least 200 px").field("width");
  if (options.height < 120) throw Error("plot height must be at least 120 px").field("height");
}

// Maps data coordinates into the plot rectangle and draws axes with 5 ticks each.
struct Axes {
  double x0, x1, y0, y1;
  cv::Rect area;
  bool integer_y = false;  // counts: whole-number ticks only
  cv::Point to_pixel(double x, double y) const {
    const double fx = (x - x0) / (x1 - x0), fy = (y - y0) / (y1 - y0);
    return {area.x + static_cast<int>(std::lround(std::clamp(fx, 0.0, 1.0) * area.width)),
            area.y + area.height -
                static_cast<int>(std::lround(std::clamp(fy, 0.0, 1.0) * area.height))};
  }
  void draw(cv::Mat& image, const PlotOptions& options) const {
    cv::rectangle(image, area, kBlack, 1);
    for (double x : detail::nice_ticks(x0, x1, 8)) {
      const cv::Point p = to_pixel(x, y0);
      cv::line(image, {p.x, area.y + area.height}, {p.x, area.y + area.height + 4}, kBlack);
      text(image, detail::format_number(x), {p.x - 12, area.y + area.height + 18}, 0.38);
    }
    // Counts: whole-number ticks up to the highest whole number on the axis.
    const double y_top = integer_y ? std::floor(y1) : y1;
    const int y_count = integer_y ? std::clamp(static_cast<int>(y_top - y0), 1, 4) : 4;
    for (double y : detail::nice_ticks(y0, y_top, y_count)) {
      const cv::Point p = to_pixel(x0, y);
      cv::line(image, {area.x, p.y}, {area.x + area.width, p.y}, cv::Scalar(230, 230, 230));
      text(image, detail::format_number(y), {4, p.y + 4}, 0.38);
    }
    cv::rectangle(image, area, kBlack, 1);
    text(image, options.title, {kLeft, 20}, 0.5);
    text(image, options.x_label, {area.x + area.width / 2 - 40, image.rows - 8});
  }
};

// [lo, hi] widened so that a constant series still gets a visible range.
void widen(double& lo, double& hi) {
  if (!(lo < hi)) {
    const double pad = std::max(1e-6, 0.1 * std::fabs(lo));
    lo -= pad;
    hi += pad;
  }
}

}  // namespace

cv::Scalar label_colour(const std::vector<std::string>& labels, const std::string& label) {
  const auto found = std::find(labels.begin(), labels.end(), label);
  const std::size_t index = found != labels.end() ? static_cast<std::size_t>(found - labels.begin())
                                                  : std::hash<std::string>{}(label);
  return kPalette[index % std::size(kPalette)];
}

cv::Mat draw_line_plot(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  check_size(options);
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const PlotSeries& s : series) {
    if (s.x.size() != s.y.size())
      throw Error("plot series '" + s.name + "' has " + std::to_string(s.x.size()) + " x and " +
                  std::to_string(s.y.size()) + " y values")
          .field("series");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i]);
      y_hi = std::max(y_hi, s.y[i]);
    }
  }
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;  // no data: empty axes
  if (y_lo > 0 && y_lo < 0.3 * y_hi) y_lo = 0;  // start at 0 when the data nearly does
  if (options.y_min) y_lo = *options.y_min;
  if (options.y_max) y_hi = *options.y_max;
  widen(x_lo, x_hi);
  widen(y_lo, y_hi);
  cv::Mat image(options.height, options.width, CV_8UC3, kWhite);
  const Axes axes{
      x_lo, x_hi, y_lo, y_hi,
      cv::Rect(kLeft, kTop, options.width - kLeft - kRight, options.height - kTop - kBottom)};
  axes.draw(image, options);
  int legend_x = options.width - kRight - 10;
  for (std::size_t k = series.size(); k-- > 0;) {  // legend right-aligned in the title row
    const PlotSeries& s = series[k];
    const cv::Scalar colour = kPalette[k % std::size(kPalette)];
    const int w = cv::getTextSize(s.name, kFont, 0.42, 1, nullptr).width;
    legend_x -= w;
    text(image, s.name, {legend_x, 20});
    cv::line(image, {legend_x - 24, 16}, {legend_x - 4, 16}, colour, 2);
    legend_x -= 40;
    std::optional<cv::Point> previous;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        previous.reset();
        continue;
      }
      const cv::Point p = axes.to_pixel(s.x[i], s.y[i]);
      if (previous) cv::line(image, *previous, p, colour, 1, cv::LINE_AA);
      if (s.x.size() <= 60) cv::circle(image, p, 2, colour, cv::FILLED, cv::LINE_AA);
      previous = p;
    }
  }
  return image;
}

cv::Mat draw_histogram(const std::vector<double>& values, const PlotOptions& options) {
  check_size(options);
  std::vector<double> finite;
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  double lo = 0, hi = 1;
  if (!finite.empty()) {
    lo = std::min(0.0, *std::min_element(finite.begin(), finite.end()));
    hi = *std::max_element(finite.begin(), finite.end());
  }
  widen(lo, hi);
  const int bins =
      options.bins > 0
          ? options.bins
          : std::max(
                1, static_cast<int>(std::ceil(std::log2(std::max<std::size_t>(1, finite.size())))) +
                       1);
  std::vector<int> counts(bins, 0);
  for (double v : finite)
    ++counts[std::min(bins - 1, static_cast<int>((v - lo) / (hi - lo) * bins))];
  const int top = std::max(1, *std::max_element(counts.begin(), counts.end()));
  cv::Mat image(options.height, options.width, CV_8UC3, kWhite);
  // Head room above the highest bar for its count; whole-number ticks.
  const Axes axes{
      lo,
      hi,
      0,
      std::max(top + 0.5, 1.15 * top),
      cv::Rect(kLeft, kTop, options.width - kLeft - kRight, options.height - kTop - kBottom),
      true};
  axes.draw(image, options);
  for (int b = 0; b < bins; ++b) {
    if (counts[b] == 0) continue;
    const cv::Point a = axes.to_pixel(lo + (hi - lo) * b / bins, counts[b]);
    const cv::Point c = axes.to_pixel(lo + (hi - lo) * (b + 1) / bins, 0);
    cv::rectangle(image, cv::Rect(cv::Point(a.x + 1, a.y), cv::Point(c.x - 1, c.y)), kPalette[0],
                  cv::FILLED);
    text(image, std::to_string(counts[b]), {(a.x + c.x) / 2 - 4, a.y - 4}, 0.38);
  }
  return image;
}

cv::Mat draw_timeline(const ScenarioResult& result, int width) {
  if (width < 300) throw Error("timeline width must be at least 300 px").field("width");
  double t_end = 0;
  for (const FrameRecord& f : result.frames) t_end = std::max(t_end, f.t);
  for (const TimelineEvent& e : result.timeline) t_end = std::max(t_end, e.t);
  if (t_end <= 0) t_end = 1;
  std::vector<std::string> kinds;  // lanes in order of first appearance
  for (const TimelineEvent& e : result.timeline)
    if (std::find(kinds.begin(), kinds.end(), e.kind) == kinds.end()) kinds.push_back(e.kind);
  constexpr int kBand = 18, kLane = 54, kLabelW = 84;
  const int plot_w = width - kLabelW - kRight;
  const int height = kTop + 2 * (kBand + 6) + static_cast<int>(kinds.size()) * kLane + kBottom;
  cv::Mat image(height, width, CV_8UC3, kWhite);
  const auto x_of = [&](double t) {
    return kLabelW + static_cast<int>(std::lround(std::clamp(t / t_end, 0.0, 1.0) * plot_w));
  };
  text(image, "timeline (simulated seconds)", {kLabelW, 20}, 0.5);
  // Bands: each frame colours [t_i, t_{i+1}).
  const auto band = [&](int y, const std::string& name, auto&& label_of) {
    text(image, name, {4, y + 13});
    for (std::size_t i = 0; i < result.frames.size(); ++i) {
      const double t0 = result.frames[i].t;
      const double t1 = i + 1 < result.frames.size() ? result.frames[i + 1].t : t0 + 1e-3 * t_end;
      const std::string& label = label_of(result.frames[i]);
      const cv::Scalar colour =
          label.empty() ? cv::Scalar(225, 225, 225) : label_colour(result.labels, label);
      cv::rectangle(
          image,
          cv::Rect(cv::Point(x_of(t0), y), cv::Point(std::max(x_of(t1), x_of(t0) + 1), y + kBand)),
          colour, cv::FILLED);
    }
    cv::rectangle(image, cv::Rect(kLabelW, y, plot_w, kBand), kGrey, 1);
  };
  int y = kTop;
  band(y, "truth", [](const FrameRecord& f) -> const std::string& { return f.truth; });
  y += kBand + 6;
  band(y, "voted", [](const FrameRecord& f) -> const std::string& { return f.voted; });
  y += kBand + 6;
  for (const std::string& kind : kinds) {
    text(image, kind, {4, y + kLane / 2});
    cv::line(image, {kLabelW, y + kLane - 4}, {kLabelW + plot_w, y + kLane - 4}, kGrey);
    // Each label goes into the first of three text rows where it does not overlap the row's
    // previous label; when none is free only the tick is drawn (report.md's table lists every
    // event). Long texts are cut.
    int row_end[3] = {-1000, -1000, -1000};
    for (const TimelineEvent& e : result.timeline) {
      if (e.kind != kind) continue;
      const int x = x_of(e.t);
      cv::line(image, {x, y + 6}, {x, y + kLane - 4}, kPalette[2], 1);
      std::string label = detail::ascii(e.text);
      if (label.size() > 32) label = label.substr(0, 31) + "~";
      const int label_w = cv::getTextSize(label, kFont, 0.36, 1, nullptr).width;
      const int label_x = x + 2 + label_w <= width - 2 ? x + 2 : x - 2 - label_w;  // keep inside
      for (int row = 0; row < 3; ++row) {
        if (label_x <= row_end[row] + 4) continue;
        row_end[row] = label_x + label_w;
        cv::putText(image, label, {label_x, y + 14 + 13 * row}, kFont, 0.36, kBlack, 1,
                    cv::LINE_AA);
        break;
      }
    }
    y += kLane;
  }
  for (double t : detail::nice_ticks(0, t_end, 10)) {  // time axis
    cv::line(image, {x_of(t), y}, {x_of(t), y + 4}, kBlack);
    text(image, detail::format_number(t), {x_of(t) - 10, y + 18}, 0.38);
  }
  // Legend of label colours.
  int legend_x = kLabelW;
  for (const std::string& label : result.labels) {
    if (legend_x > width - 80) break;
    cv::rectangle(image, cv::Rect(legend_x, height - 16, 12, 12),
                  label_colour(result.labels, label), cv::FILLED);
    text(image, label, {legend_x + 16, height - 6}, 0.38);
    legend_x += 24 + cv::getTextSize(label, kFont, 0.38, 1, nullptr).width;
  }
  return image;
}

}  // namespace icub::scenarios
