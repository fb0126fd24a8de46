#include "perception/image_crop.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"

namespace icub::perception {

int default_crop_side(CropMode mode, cv::Size image_size) {
  const int side_at_320 = mode == CropMode::human ? 80 : 160;
  return std::max(1, int(std::lround(side_at_320 * image_size.width / 320.0)));
}

ImageCrop crop_square(const cv::Mat& image, const ImageBox& box, int side, CropBorder border,
                      cv::Scalar pad_value) {
  if (image.empty()) throw Error("cannot crop an empty image").field("crop_square.image");
  if (side <= 0) throw Error("crop side must be positive").field("crop_square.side");
  const cv::Point2d centre = box.centre();
  cv::Rect window(int(std::lround(centre.x - 0.5 * side)), int(std::lround(centre.y - 0.5 * side)),
                  side, side);
  ImageCrop crop;
  if (border == CropBorder::shift) {
    if (side > image.cols || side > image.rows)
      throw Error("crop side " + std::to_string(side) + " does not fit a " +
                  std::to_string(image.cols) + "x" + std::to_string(image.rows) + " image")
          .field("crop_square.side");
    window.x = std::clamp(window.x, 0, image.cols - side);
    window.y = std::clamp(window.y, 0, image.rows - side);
    crop.image = image(window).clone();
  } else {
    crop.image = cv::Mat(side, side, image.type(), pad_value);
    const cv::Rect inside = window & cv::Rect(0, 0, image.cols, image.rows);
    if (inside.area() > 0)
      image(inside).copyTo(crop.image(
          cv::Rect(inside.x - window.x, inside.y - window.y, inside.width, inside.height)));
  }
  crop.window = window;
  return crop;
}

}  // namespace icub::perception
