// Image helpers shared by the recognition stages: any OpenCV image in, what the stages need out.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace icub::recognition {

// Grey single-channel float image in [0,1], from 8-bit or 16-bit or float grey, BGR or BGRA.
// Throws icub::Error (field "image") for an empty image or an unsupported type.
cv::Mat to_grey_float(const cv::Mat& image);

// Reads an image file (png, jpg, jpeg, ppm, pgm) as 8-bit BGR. Throws icub::Error naming the path
// when the file is missing, unreadable or empty.
cv::Mat read_image(const std::string& path);

}  // namespace icub::recognition
