// Frame capture — one exploration Frame (sim/exploration/frame.hpp) from a World and
// its CameraRenderer, shared by the human-mode and robot-mode sessions.
//
// capture_frame renders the left eye (RGB + the segmentation pass, which the true box needs; depth
// only if asked) and the right eye if asked, then fills the ground truth:
//   - box_true: the bounding box of the shown object's segmentation pixels (none if unseen);
//   - visible_fraction: visible object pixels / object pixels with the occluders hidden. The
//     occluder pass (a callback that renders the left-eye segmentation without the occluders)
//     costs a frame, so it runs only when an occluder's pixels touch the object's box (or the
//     object is not seen at all while an occluder is in view); otherwise nothing can hide the
//     object and the fraction is 1 (0 when the object is out of view). Without a callback the
//     fraction is 1 whenever the object is seen;
//   - object_centre_px: the projection of the centre of the object's bounding box;
//   - joints by official name, the camera pose and K, the time;
//   - finally the eye images through the eye cameras (sim/camera/eye_cameras.hpp): linear light,
//     vignetting, the exposure's motion blur (sub-frames rendered between the previous frame's
//     state and this one when the image moved), auto exposure and white balance, Bayer mosaic,
//     noise, ADC, demosaicing, tone curve. The session's EyeCameras carry the cameras' state from
//     frame to frame; without them each frame is a first frame (no adaptation, no motion blur).
//     The ground truth (segmentation, boxes, depth) is that of the frame's instant.
// The detector or the kinematics then supply the detected box: set_detected_box fills
// box_detected, the IoU with the true box and the square crop around the detected box.
//
//   FrameCaptureRequest request;  request.object = "held";  request.outputs = options.outputs;
//   request.day = &options.day;   request.frame_seed = seed ^ index;
//   request.cameras = &cameras;   // the session's EyeCameras
//   Frame frame = capture_frame(world, renderer, request);
//   set_detected_box(frame, detection_box, crop_side_for(outputs, CropMode::human));
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "perception/image_crop.hpp"
#include "sim/camera/eye_cameras.hpp"
#include "sim/exploration/acquisition_day.hpp"
#include "sim/exploration/frame.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {

struct FrameCaptureRequest {
  std::string object;                   // scene name of the shown object (World::object)
  SessionOutputs outputs;               // image size, which images to keep, right eye
  const AcquisitionDay* day = nullptr;  // the eye cameras' day; nullptr: the renders as they are
  // The session's eye cameras (started on their first frame from the day and frame_seed);
  // nullptr: a camera for this frame alone, seeded by frame_seed.
  EyeCameras* cameras = nullptr;
  std::uint64_t frame_seed = 0;
  std::string left_camera = "left_eye", right_camera = "right_eye";
  // False: the right eye's image without motion blur's extra renders (a session that only
  // measures depth with it and does not keep it).
  bool right_eye_motion_blur = true;
  // Segmentation ids that may hide the object (human: segmentation_id::demonstrator, robot:
  // segmentation_id::robot) and a callback rendering the left-eye segmentation (CV_32S, same
  // size) with them hidden. Empty callback: visible_fraction is 1 whenever the object is seen.
  std::vector<int> occluder_ids;
  std::function<cv::Mat()> segmentation_without_occluders;
};

// Renders and fills every Frame field but index, mode, box_detected, iou and crop. The object's
// catalogue entry names category and instance. Throws icub::Error for an unknown object.
Frame capture_frame(World& world, CameraRenderer& renderer, const FrameCaptureRequest& request);

// Box of the pixels equal to `id` in a CV_32S segmentation; none if there are none.
std::optional<perception::ImageBox> segmentation_box(const cv::Mat& segmentation, int id,
                                                     int* pixels = nullptr);

// Sets box_detected, iou (0 if either box is missing) and the square crop of side `crop_side`
// around the detected box (CropBorder::shift; empty without a box) with its window.
void set_detected_box(Frame& frame, const std::optional<perception::ImageBox>& box, int crop_side);

// The crop side of a session: outputs.crop_side, or the real app's default for the mode.
int crop_side_for(const SessionOutputs& outputs, perception::CropMode mode);

// Joint positions of the robot (hinge and slide joints of the world), by name.
std::map<std::string, double> joint_positions(const World& world);

}  // namespace icub::sim
