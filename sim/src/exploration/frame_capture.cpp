#include "sim/exploration/frame_capture.hpp"

#include <algorithm>
#include <climits>

#include "common/error.hpp"
#include "common/frame_stage_timer.hpp"
#include "sim/camera/motion_blur.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {
namespace {

// Beyond the object's bounding sphere: the segmentation pass draws nothing farther.
constexpr double kSegmentationMarginM = 0.05;

// Half the object's largest extent (m): a sphere about its centre that holds it in any pose.
double bounding_radius(const ObjectSpec& spec) {
  return spec.size.norm() / 2.0;
}

// True if any pixel of `ids` lies in `box` grown by `margin` pixels.
bool any_id_near(const cv::Mat& segmentation, const std::vector<int>& ids,
                 const perception::ImageBox& box, int margin) {
  const int x0 = std::max(0, static_cast<int>(box.x) - margin);
  const int y0 = std::max(0, static_cast<int>(box.y) - margin);
  const int x1 = std::min(segmentation.cols, static_cast<int>(box.x + box.width) + margin);
  const int y1 = std::min(segmentation.rows, static_cast<int>(box.y + box.height) + margin);
  for (int r = y0; r < y1; ++r) {
    const int* row = segmentation.ptr<int>(r);
    for (int c = x0; c < x1; ++c) {
      if (std::find(ids.begin(), ids.end(), row[c]) != ids.end()) return true;
    }
  }
  return false;
}

bool any_id(const cv::Mat& segmentation, const std::vector<int>& ids) {
  return any_id_near(
      segmentation, ids,
      perception::ImageBox{0, 0, double(segmentation.cols), double(segmentation.rows)}, 0);
}

ViewSample view_of(const CameraImage& image, const Pose& object, const Eigen::Vector3d& centre,
                   const ObjectSpec& spec) {
  ViewSample view;
  view.world_from_camera = image.world_from_camera;
  view.object_centre = centre;
  view.object_rotation = object.rotation;
  view.object_radius = bounding_radius(spec);
  return view;
}

}  // namespace

std::optional<perception::ImageBox> segmentation_box(const cv::Mat& segmentation, int id,
                                                     int* pixels) {
  if (segmentation.type() != CV_32S)
    throw Error("segmentation must be CV_32S").field("segmentation");
  int x0 = INT_MAX, y0 = INT_MAX, x1 = -1, y1 = -1, count = 0;
  for (int r = 0; r < segmentation.rows; ++r) {
    const int* row = segmentation.ptr<int>(r);
    for (int c = 0; c < segmentation.cols; ++c) {
      if (row[c] != id) continue;
      ++count;
      x0 = std::min(x0, c);
      x1 = std::max(x1, c);
      y0 = std::min(y0, r);
      y1 = std::max(y1, r);
    }
  }
  if (pixels != nullptr) *pixels = count;
  if (count == 0) return std::nullopt;
  return perception::ImageBox{double(x0), double(y0), double(x1 - x0 + 1), double(y1 - y0 + 1)};
}

std::map<std::string, double> joint_positions(const World& world) {
  std::map<std::string, double> joints;
  for (const std::string& name : world.joint_names()) joints[name] = world.joint_position(name);
  return joints;
}

int crop_side_for(const SessionOutputs& outputs, perception::CropMode mode) {
  return outputs.crop_side > 0 ? outputs.crop_side
                               : default_crop_side(mode, cv::Size(outputs.width, outputs.height));
}

Frame capture_frame(World& world, CameraRenderer& renderer, const FrameCaptureRequest& request) {
  // What a session does after capturing is find the box and steer the gaze: "detect".
  FrameStageScope stage(FrameStage::capture);
  stage.set_next(FrameStage::detect);
  const PlacedObject& placed = world.object(request.object);
  const ObjectSpec& spec = ObjectCatalogue::builtin().get(placed.catalogue_name);
  const SessionOutputs& out = request.outputs;

  Frame frame;
  frame.t = world.time();
  frame.object = placed.catalogue_name;
  frame.category = spec.category;
  frame.instance = std::to_string(spec.instance);

  const Pose pose = world.object_pose(request.object);
  const Eigen::Vector3d centre =
      pose.position + pose.rotation * Eigen::Vector3d(0.0, 0.0, spec.size.z() / 2.0);

  RenderRequest left_request;
  left_request.width = out.width;
  left_request.height = out.height;
  left_request.depth = out.depth;
  left_request.segmentation = true;  // the true box needs it
  if (!out.segmentation_image) {
    // The box and the occluder check need the labels on and next to the object only.
    const Eigen::Vector3d eye = camera_pose(world, request.left_camera).translation();
    left_request.segmentation_max_distance_m =
        (centre - eye).norm() + bounding_radius(spec) + kSegmentationMarginM;
  }
  CameraImage left = renderer.render(request.left_camera, left_request);
  frame.K = left.K;
  frame.world_from_camera = left.world_from_camera;
  if (out.depth) frame.depth = left.depth;

  int visible_pixels = 0;
  frame.box_true = segmentation_box(left.segmentation, placed.segmentation_id, &visible_pixels);
  // Occlusion: only worth a pass when an occluder is next to (or instead of) the object.
  const bool may_be_occluded =
      !request.occluder_ids.empty() &&
      (frame.box_true ? any_id_near(left.segmentation, request.occluder_ids, *frame.box_true, 1)
                      : any_id(left.segmentation, request.occluder_ids));
  if (may_be_occluded && request.segmentation_without_occluders) {
    int unoccluded_pixels = 0;
    segmentation_box(request.segmentation_without_occluders(), placed.segmentation_id,
                     &unoccluded_pixels);
    frame.visible_fraction =
        unoccluded_pixels > 0
            ? std::min(1.0, static_cast<double>(visible_pixels) / unoccluded_pixels)
            : 0.0;
  } else {
    frame.visible_fraction = visible_pixels > 0 ? 1.0 : 0.0;
  }
  if (out.segmentation_image) frame.segmentation = left.segmentation;

  frame.world_from_object.linear() = pose.rotation.toRotationMatrix();
  frame.world_from_object.translation() = pose.position;
  const Eigen::Vector2d uv = left.project(centre);
  frame.object_centre_px = cv::Point2d(uv.x(), uv.y());

  CameraImage right;
  if (out.right_eye) {
    RenderRequest right_request;
    right_request.width = out.width;
    right_request.height = out.height;
    right = renderer.render(request.right_camera, right_request);
    frame.right_K = right.K;
    frame.right_world_from_camera = right.world_from_camera;
  }
  frame.joints = joint_positions(world);

  if (request.day == nullptr) {
    frame.rgb = left.rgb;
    frame.right_rgb = right.rgb;
    return frame;
  }
  EyeCameras one_frame;
  EyeCameras& cameras = request.cameras != nullptr ? *request.cameras : one_frame;
  if (!cameras.started()) {
    const auto [red, blue] = white_balance_start(*request.day);
    cameras.start(camera_parameters(*request.day), request.frame_seed, red, blue);
  }
  const double nominal_interval = 1.0 / out.frame_rate;
  const double interval = cameras.has_previous() && world.time() > cameras.previous_time() + 1e-9
                              ? world.time() - cameras.previous_time()
                              : nominal_interval;
  frame.rgb = cameras.expose(0, world, renderer, request.left_camera, left,
                             view_of(left, pose, centre, spec), interval);
  if (out.right_eye) {
    frame.right_rgb =
        cameras.expose(1, world, renderer, request.right_camera, right,
                       view_of(right, pose, centre, spec), interval, request.right_eye_motion_blur);
  }
  cameras.finish_frame(world);
  return frame;
}

void set_detected_box(Frame& frame, const std::optional<perception::ImageBox>& box, int crop_side) {
  const FrameStageScope stage(FrameStage::crop);
  frame.box_detected = box;
  frame.iou = box && frame.box_true ? iou(*box, *frame.box_true) : 0.0;
  frame.crop = cv::Mat();
  frame.crop_window.reset();
  if (!box) return;
  perception::ImageCrop crop = crop_square(frame.rgb, *box, crop_side);
  frame.crop = std::move(crop.image);
  frame.crop_window = perception::ImageBox{double(crop.window.x), double(crop.window.y),
                                           double(crop.window.width), double(crop.window.height)};
}

}  // namespace icub::sim
