// ImageBox — an axis-aligned box in pixel coordinates, [x, y, width, height] with (x, y) the
// top-left corner (pixels, x right, y down, the pixel grid's origin at the top-left corner of the
// top-left pixel). The unit of the twin's detected and true boxes, of crops and of the dataset
// manifests ("box_detected": [x, y, w, h]).
//
//   ImageBox a{10, 20, 40, 30};
//   double overlap = iou(a, ImageBox{20, 20, 40, 30});   // 0.6
#pragma once

#include <algorithm>
#include <opencv2/core.hpp>

namespace icub::perception {

struct ImageBox {
  double x = 0.0;       // left edge (pixels)
  double y = 0.0;       // top edge (pixels)
  double width = 0.0;   // pixels, ≥ 0
  double height = 0.0;  // pixels, ≥ 0

  double area() const { return std::max(0.0, width) * std::max(0.0, height); }
  cv::Point2d centre() const { return {x + 0.5 * width, y + 0.5 * height}; }
  bool contains(cv::Point2d p) const {
    return p.x >= x && p.x <= x + width && p.y >= y && p.y <= y + height;
  }
  bool operator==(const ImageBox&) const = default;
};

// Intersection over union; 0 when either box is empty.
inline double iou(const ImageBox& a, const ImageBox& b) {
  const double ix = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
  const double iy = std::min(a.y + a.height, b.y + b.height) - std::max(a.y, b.y);
  if (ix <= 0.0 || iy <= 0.0) return 0.0;
  const double inter = ix * iy;
  const double uni = a.area() + b.area() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

}  // namespace icub::perception
