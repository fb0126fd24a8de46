// Square crops around a box centre — what the robot's on-the-fly recognition app feeds the coder:
// side 80 px in human mode, 160 px in robot mode, at 320×240 (a radius of 40 / 80 px around the
// target; docs/robot.md#the-robots-own-recognition-apps). The crop keeps its side S at the image
// borders in one of two ways:
//  - CropBorder::shift (default): the S×S window is moved inside the image, so every crop pixel
//    is a real pixel and the box centre is off-centre near the borders (S must fit the image);
//  - CropBorder::pad: the window stays centred on the box and pixels outside the image are
//    filled with `pad_value` (S may exceed the image).
//
//   ImageCrop crop = crop_square(frame, detection.box, default_crop_side(CropMode::human,
//   frame.size())); cv::imwrite("crop.png", crop.image);      // S×S, a deep copy
#pragma once

#include <opencv2/core.hpp>

#include "perception/image_box.hpp"

namespace icub::perception {

enum class CropBorder { shift, pad };
enum class CropMode { human, robot };

struct ImageCrop {
  cv::Mat image;    // S×S, same type as the input, owns its pixels
  cv::Rect window;  // the crop window in image coordinates (may extend outside with `pad`)
};

// The real app's side scaled with the image width: 80 (human) / 160 (robot) at 320 px wide.
int default_crop_side(CropMode mode, cv::Size image_size);

// Crop of side `side` centred on the box centre (rounded to the nearest pixel). Throws
// icub::Error for an empty image, side ≤ 0, or (with `shift`) a side larger than the image.
ImageCrop crop_square(const cv::Mat& image, const ImageBox& box, int side,
                      CropBorder border = CropBorder::shift, cv::Scalar pad_value = cv::Scalar());

}  // namespace icub::perception
