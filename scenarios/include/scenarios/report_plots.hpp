// Report plots — small OpenCV charts for the scenario reports (scenarios/scenario_report.hpp):
// a line plot of one or more series, a histogram, and the timeline of a run (truth and voted
// answers per frame as coloured bands, commands/answers/actions as labelled ticks). White
// background, BGR 8-bit, no dependencies beyond OpenCV's imgproc.
//
// (`icub-twin stability --plot` draws a bar chart of per-coder means and `sweep --plot`
// accuracy against K, both specific to their reports; these are the time-series charts a
// scenario needs, which neither provides.)
//
//   cv::Mat plot = draw_line_plot({{"msd", t, msd}}, {.title = "code MSD", .x_label = "t (s)"});
//   cv::Mat hist = draw_histogram(reaction_times, {.title = "reaction time", .x_label = "s"});
//   cv::Mat strip = draw_timeline(result);
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario_result.hpp"

namespace icub::scenarios {

struct PlotSeries {
  std::string name;          // legend text
  std::vector<double> x, y;  // same length; non-finite points are skipped
};

struct PlotOptions {
  std::string title = {};
  std::string x_label = {};
  int width = 720;   // pixels, ≥ 200
  int height = 260;  // pixels, ≥ 120
  std::optional<double> y_min =
      std::nullopt;  // default: the data's range (with 0 when it is close)
  std::optional<double> y_max = std::nullopt;
  int bins = 0;  // histogram only: 0 picks Sturges' rule, ceil(log2 n) + 1
};

// Throws icub::Error when a series' x and y differ in length or the size is too small.
cv::Mat draw_line_plot(const std::vector<PlotSeries>& series, const PlotOptions& options);

// Bars counting `values` in equal-width bins from 0 (or the minimum, if negative) to the maximum.
cv::Mat draw_histogram(const std::vector<double>& values, const PlotOptions& options);

// The run against simulated time: a "truth" and a "voted" band from result.frames (one colour
// per label, grey for none) and one lane of ticks per timeline kind, labelled with the event text.
cv::Mat draw_timeline(const ScenarioResult& result, int width = 1000);

// A distinct colour per label, stable for a given label list (BGR).
cv::Scalar label_colour(const std::vector<std::string>& labels, const std::string& label);

}  // namespace icub::scenarios
