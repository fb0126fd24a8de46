#include "recognition/image.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"

namespace icub::recognition {

cv::Mat to_grey_float(const cv::Mat& image) {
  if (image.empty()) throw Error("empty image").field("image");
  cv::Mat grey;
  switch (image.channels()) {
    case 1:
      grey = image;
      break;
    case 3:
      cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
      break;
    default:
      throw Error("unsupported channel count " + std::to_string(image.channels())).field("image");
  }
  double scale = 1.0;
  switch (grey.depth()) {
    case CV_8U:
      scale = 1.0 / 255.0;
      break;
    case CV_16U:
      scale = 1.0 / 65535.0;
      break;
    case CV_32F:
    case CV_64F:
      scale = 1.0;
      break;
    default:
      throw Error("unsupported pixel depth").field("image");
  }
  cv::Mat result;
  grey.convertTo(result, CV_32F, scale);
  return result;
}

cv::Mat read_image(const std::string& path) {
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (image.empty())
    throw Error("cannot read image (missing, unreadable or not an image)").file(path);
  return image;
}

}  // namespace icub::recognition
