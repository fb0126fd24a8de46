// Overlays on eye frames: the crop box and the answers, for report pictures and the video
// (scenarios/scenario_report.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "report/report_format.hpp"
#include "scenarios/scenario_report.hpp"

namespace icub::scenarios {
namespace {

// Text with a dark backing box so it stays readable on any background.
void put_label(cv::Mat& image, const std::string& utf8, cv::Point origin, double scale,
               const cv::Scalar& colour) {
  int baseline = 0;
  const std::string text = detail::ascii(utf8);
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  origin.x = std::clamp(origin.x, 0, std::max(0, image.cols - size.width - 2));
  origin.y =
      std::clamp(origin.y, size.height + 2, std::max(size.height + 2, image.rows - baseline));
  cv::rectangle(image, {origin.x - 1, origin.y - size.height - 2},
                {origin.x + size.width + 1, origin.y + baseline}, cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

}  // namespace

void draw_overlay(cv::Mat& bgr, const FrameRecord& record) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw Error("draw_overlay needs a non-empty 8-bit BGR image").field("bgr");
  const double scale = std::clamp(bgr.cols / 700.0, 0.35, 1.2);
  const std::string& answer = record.voted.empty() ? record.predicted : record.voted;
  cv::Scalar colour(0, 220, 255);  // yellow: nothing to compare with
  if (!record.truth.empty() && !answer.empty())
    colour = answer == record.truth ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 230);
  char header[160];
  std::snprintf(header, sizeof(header), "t = %.2f s  truth %s", record.t,
                record.truth.empty() ? "-" : record.truth.c_str());
  put_label(bgr, header, {3, 3 + static_cast<int>(22 * scale)}, scale, cv::Scalar(255, 255, 255));
  if (!record.box) return;
  const perception::ImageBox& box = *record.box;
  const cv::Rect rect(static_cast<int>(std::lround(box.x)), static_cast<int>(std::lround(box.y)),
                      static_cast<int>(std::lround(box.width)),
                      static_cast<int>(std::lround(box.height)));
  cv::rectangle(bgr, rect, colour, std::max(1, static_cast<int>(2 * scale + 0.5)), cv::LINE_AA);
  std::string text = record.predicted.empty() ? "?" : record.predicted;
  text += " | voted " + (record.voted.empty() ? std::string("-") : record.voted);
  put_label(bgr, text, {rect.x, rect.y - 4}, scale, colour);
}

ReportPicture annotated_picture(const cv::Mat& bgr, const FrameRecord& record,
                                std::string caption) {
  ReportPicture picture;
  picture.caption = std::move(caption);
  picture.image = bgr.clone();
  draw_overlay(picture.image, record);
  return picture;
}

}  // namespace icub::scenarios
