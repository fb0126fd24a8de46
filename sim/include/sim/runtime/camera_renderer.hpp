// CameraRenderer — off-screen images of a World: RGB, depth in metres, segmentation by catalogue
// object id, the intrinsic matrix K and the camera pose, from a named model camera (the eyes
// `left_eye`, `right_eye`) or from a free look-at camera.
//
// It owns an off-screen GL context (sim/runtime/gl_context.hpp, OSMesa or EGL), the MuJoCo scene
// and render context, all RAII. Images are any size up to the model's off-screen buffer
// (<visual><global offwidth offheight>, set by sim/model/scene_builder.hpp). Conventions:
//   - rgb: CV_8UC3, BGR channel order (OpenCV's, cv::imwrite-ready), top row first;
//   - depth: CV_32F, metres along the optical axis (camera z, not the ray length), linearised from
//     the GL depth buffer d in [0, 1]: z = n / (1 − d·(1 − n/f)), n = znear·extent,
//     f = zfar·extent (MuJoCo's depth buffer is nonlinear);
//   - segmentation: CV_32S ids (sim/objects/object_catalogue.hpp): 0 background, 1 robot, 2 table,
//     3 room and clutter, objects ≥ 10 — MuJoCo renders segid+1 packed in RGB (mjRND_SEGMENT +
//     mjRND_IDCOLOR), decoded as scn.geoms[segid] → geom → body → id; with multisampling
//     (quality mode) edge pixels may carry a wrong id;
//   - K: pinhole intrinsics with the pixel-centre convention "pixel (c, r) covers [c, c+1) ×
//     [r, r+1)": a point projecting to (u, v) = K·X/Z lies in pixel (floor u, floor v); for a
//     centred camera cx = W/2, cy = H/2 and fx = fy = H / (2·tan(fovy/2));
//   - pose: world_from_camera, OpenCV axes (x right, y down, z forward along the optical axis),
//     so a world point X projects to K · (R^T (X − t)).
// Speed mode draws no shadows, reflections or skybox haze; quality mode draws shadows and
// reflections (multisampling and shadow-map size are fixed by the model, SceneBuildOptions).
//
//   icub::sim::CameraRenderer renderer(world);
//   icub::sim::CameraImage eye = renderer.render("left_eye", {.width = 320, .height = 240});
//   cv::imwrite("left.png", eye.rgb);
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/model/scene_builder.hpp"
#include "sim/runtime/gl_context.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {

struct RenderRequest {
  int width = 320;            // pixels, ≤ the model's off-screen width
  int height = 240;           // pixels, ≤ the model's off-screen height
  bool depth = false;         // also read the depth buffer (costs a read-back)
  bool segmentation = false;  // also render the segmentation pass (costs a second frame)
  bool rgb = true;            // false: no colour pass (CameraImage::rgb and depth stay empty)
  // Leave the robot's geoms (segmentation_id::robot) out of every pass: what the camera would
  // see without the robot, e.g. the object pixels that the hand hides (robot-mode visible
  // fraction).
  bool hide_robot = false;
  // ≥ 0: draw only the geoms of this segmentation id (e.g. the shown object alone: the pixels
  // it would cover with nothing in front of it).
  int only_label = -1;
  // > 0: the segmentation pass leaves out every geom lying wholly farther than this from the
  // camera (m): the labels stay exact wherever the visible surface is nearer, e.g. all over an
  // object whose far side is nearer, and the pass draws far less of a cluttered room.
  double segmentation_max_distance_m = 0.0;
};

// A free camera at `position` looking at `target` (world frame, m) with +z up in the image.
struct LookAtCamera {
  Eigen::Vector3d position{-0.2, 0.0, 1.3};
  Eigen::Vector3d target{0.45, 0.0, 0.6};
  double fovy_degrees = 45.0;  // vertical field of view, (0, 180)
};

struct CameraImage {
  cv::Mat rgb;           // CV_8UC3 BGR, top row first
  cv::Mat depth;         // CV_32F metres (empty unless requested)
  cv::Mat segmentation;  // CV_32S catalogue ids (empty unless requested)
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();  // OpenCV axes
  double near = 0.0, far = 0.0;                                         // clipping planes used, m
  double time = 0.0;  // simulation time of the frame, s

  // Pixel coordinates (u, v) of a world point, with this image's K and pose; z ≤ 0: behind.
  Eigen::Vector2d project(const Eigen::Vector3d& world_point) const;
};

struct CameraRendererOptions {
  RenderQuality quality = RenderQuality::speed;
  int max_geoms = 5000;  // capacity of the MuJoCo scene (abstract geoms per frame)
  // Speed mode: leave out the geoms whose bounding sphere lies outside the view frustum (llvmpipe
  // transforms and clips every triangle it is given; from an eye most of the robot is out of
  // view). The images are the same either way (tested); false is for that test.
  bool cull_outside_view = true;
  void check() const;  // throws icub::Error naming the bad field
};

class CameraRenderer {
 public:
  // Creates a GL context and MuJoCo's render context for `world`'s model; `world` must outlive
  // the renderer. Throws icub::Error if no off-screen GL is available.
  explicit CameraRenderer(World& world, const CameraRendererOptions& options = {});
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // A named model camera (e.g. "left_eye"); an unknown name throws, listing the cameras.
  CameraImage render(const std::string& camera, const RenderRequest& request);
  CameraImage render(const LookAtCamera& camera, const RenderRequest& request);

  std::vector<std::string> camera_names() const;
  int max_width() const;  // the off-screen buffer size
  int max_height() const;
  std::string gl_renderer() const { return gl_.renderer(); }

 private:
  struct Mujoco;  // mjvScene, mjvOption, mjrContext
  CameraImage render_scene(mjvCamera& camera, const LookAtCamera* look_at,
                           const RenderRequest& request);

  World& world_;
  CameraRendererOptions options_;
  GlContext gl_;
  std::unique_ptr<Mujoco> mujoco_;
  std::vector<int> geom_label_;  // segmentation id per model geom
};

}  // namespace icub::sim
