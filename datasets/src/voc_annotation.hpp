// The detection release's per-frame annotation: one Pascal-VOC XML file per left frame, with the
// fields the iCubWorld Transformations detection loaders read (docs/datasets.md#detection-release)
// — size, one object named by its instance ("mug1"), its box — and the tracker's extras the real
// files carry (time stamps, day, camera, set, centroid, blob pixels).
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "perception/image_box.hpp"

namespace icub::datasets {

struct VocAnnotation {
  std::string folder;    // "mug/mug1/ROT2D/day5/left"
  std::string filename;  // the frame's name without extension, "00005481"
  cv::Size size{640, 480};
  double image_time = 0.0, box_time = 0.0;  // epoch seconds
  std::string day;                          // "day5"
  std::string camera = "left";
  std::string object, category, set;  // "mug1", "mug", "ROT2D"
  perception::ImageBox box;           // whole pixels inside the image
  cv::Point2d centroid;
  int blob_pixels = 0;
};

// The XML text (UTF-8, one element per line). Box corners: xmin = x, ymin = y, xmax = x + w,
// ymax = y + h; `truncated` is 1 when the box touches the image border.
std::string voc_annotation_xml(const VocAnnotation& annotation);

}  // namespace icub::datasets
