#include "sim/runtime/camera_renderer.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/frame_stage_timer.hpp"

namespace icub::sim {

struct CameraRenderer::Mujoco {
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  std::vector<int> label_of_segid;    // per frame: scene geom segid → segmentation id
  std::vector<unsigned char> pixels;  // RGB read-back, bottom row first
  std::vector<float> depth;           // depth read-back, bottom row first

  Mujoco(const mjModel& model, int max_geoms) {
    mjv_defaultScene(&scene);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
    // No sites, frames or labels in camera images: only what a real camera would see.
    for (int g = 0; g < mjNGROUP; ++g) option.sitegroup[g] = 0;
    mjv_makeScene(&model, &scene, max_geoms);
    mjr_makeContext(&model, &context, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    if (context.currentBuffer != mjFB_OFFSCREEN) {
      throw Error("MuJoCo has no off-screen buffer (offwidth/offheight 0?)");
    }
  }
  ~Mujoco() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
  Mujoco(const Mujoco&) = delete;
  Mujoco& operator=(const Mujoco&) = delete;
};

namespace {

void set_flags(mjvScene& scene, RenderQuality quality, bool segmentation) {
  const bool nice = quality == RenderQuality::quality && !segmentation;
  scene.flags[mjRND_SHADOW] = nice;
  scene.flags[mjRND_REFLECTION] = nice;
  scene.flags[mjRND_HAZE] = nice;
  scene.flags[mjRND_SKYBOX] = !segmentation;
  scene.flags[mjRND_SEGMENT] = segmentation;
  scene.flags[mjRND_IDCOLOR] = segmentation;
}

// The GL camera of a look-at request: both eyes of MuJoCo's stereo pair at one point.
void set_look_at(mjvScene& scene, const LookAtCamera& camera) {
  const Eigen::Vector3d forward = (camera.target - camera.position).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - forward.z() * forward;
  if (up.norm() < 1e-6)
    up = Eigen::Vector3d::UnitX() - forward.x() * forward;  // looking straight down
  up.normalize();
  const double half_height = std::tan(camera.fovy_degrees * M_PI / 360.0);
  for (mjvGLCamera& gl : scene.camera) {
    for (int i = 0; i < 3; ++i) {
      gl.pos[i] = static_cast<float>(camera.position[i]);
      gl.forward[i] = static_cast<float>(forward[i]);
      gl.up[i] = static_cast<float>(up[i]);
    }
    gl.frustum_center = 0.0f;
    gl.frustum_top = static_cast<float>(gl.frustum_near * half_height);
    gl.frustum_bottom = -gl.frustum_top;
  }
}

// Drops the robot's geoms from the abstract scene (keeping the others in order, segids intact).
void remove_robot_geoms(mjvScene& scene, const std::vector<int>& geom_label) {
  const int robot = scene_ids().robot;
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& geom = scene.geoms[i];
    const bool is_robot = geom.objtype == mjOBJ_GEOM && geom.objid >= 0 &&
                          geom.objid < static_cast<int>(geom_label.size()) &&
                          geom_label[geom.objid] == robot;
    if (!is_robot) scene.geoms[kept++] = geom;
  }
  scene.ngeom = kept;
}

// Keeps only the model geoms labelled `label` (RenderRequest::only_label).
void keep_only_label(mjvScene& scene, const std::vector<int>& geom_label, int label) {
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& geom = scene.geoms[i];
    if (geom.objtype == mjOBJ_GEOM && geom.objid >= 0 &&
        geom.objid < static_cast<int>(geom_label.size()) && geom_label[geom.objid] == label)
      scene.geoms[kept++] = geom;
  }
  scene.ngeom = kept;
}

// The radius a cull may trust for a scene geom: its model geom's bounding sphere with a margin
// for float rounding, or 0 for decor, planes and height fields (no finite bound: never culled).
double cull_radius(const mjvGeom& geom, const mjModel& m) {
  if (geom.objtype != mjOBJ_GEOM || geom.objid < 0 || geom.objid >= m.ngeom ||
      geom.type == mjGEOM_PLANE || geom.type == mjGEOM_HFIELD || !(m.geom_rbound[geom.objid] > 0))
    return 0.0;
  return 1.01 * m.geom_rbound[geom.objid] + 0.01;
}

// Drops the model geoms whose bounding sphere lies wholly outside the view frustum of `gl` (the
// camera mjr_render uses) for a `width`×`height` viewport: llvmpipe transforms, clips and sets
// up every triangle of every geom it is given, and from an eye most of the robot and much of the
// room is out of view. A culled geom could not have covered a pixel, so images are unchanged
// (no shadows or reflections here: only called in speed mode and for segmentation). Decor and
// planes (no finite bound) are kept; segids stay those of mjv_updateScene.
void cull_outside_view(mjvScene& scene, const mjModel& m, const mjvGLCamera& gl, int width,
                       int height) {
  const Eigen::Vector3d position(gl.pos[0], gl.pos[1], gl.pos[2]);
  const Eigen::Vector3d forward =
      Eigen::Vector3d(gl.forward[0], gl.forward[1], gl.forward[2]).normalized();
  const Eigen::Vector3d up = Eigen::Vector3d(gl.up[0], gl.up[1], gl.up[2]).normalized();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const double near = gl.frustum_near, far = gl.frustum_far;
  // mjr_render widens the frustum to the viewport's aspect (as K in render_scene).
  const double half_width =
      0.5 * double(width) / double(height) * (gl.frustum_top - gl.frustum_bottom);
  // Side planes through the eye: x = a·z (right), x = b·z (left), y = t·z (top), y = o·z (bottom).
  const double a = (gl.frustum_center + half_width) / near;
  const double b = (gl.frustum_center - half_width) / near;
  const double t = gl.frustum_top / near, o = gl.frustum_bottom / near;
  const double na = std::sqrt(1 + a * a), nb = std::sqrt(1 + b * b);
  const double nt = std::sqrt(1 + t * t), no = std::sqrt(1 + o * o);
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& geom = scene.geoms[i];
    bool outside = false;
    if (const double r = cull_radius(geom, m); r > 0) {
      const Eigen::Vector3d v = Eigen::Vector3d(geom.pos[0], geom.pos[1], geom.pos[2]) - position;
      const double x = v.dot(right), y = v.dot(up), z = v.dot(forward);
      outside = z + r < near || z - r > far || (x - a * z) / na > r || (b * z - x) / nb > r ||
                (y - t * z) / nt > r || (o * z - y) / no > r;
    }
    if (!outside) scene.geoms[kept++] = geom;
  }
  scene.ngeom = kept;
}

// Drops the model geoms whose bounding sphere lies wholly farther than `distance` from
// `position` (RenderRequest::segmentation_max_distance_m): they can hide nothing nearer. Planes
// and geoms without a finite bound are kept.
void cull_farther_than(mjvScene& scene, const mjModel& m, const Eigen::Vector3d& position,
                       double distance) {
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& geom = scene.geoms[i];
    bool beyond = false;
    if (const double r = cull_radius(geom, m); r > 0) {
      beyond =
          (Eigen::Vector3d(geom.pos[0], geom.pos[1], geom.pos[2]) - position).norm() - r > distance;
    }
    if (!beyond) scene.geoms[kept++] = geom;
  }
  scene.ngeom = kept;
}

}  // namespace

Eigen::Vector2d CameraImage::project(const Eigen::Vector3d& world_point) const {
  const Eigen::Vector3d in_camera = world_from_camera.inverse() * world_point;
  const Eigen::Vector3d pixel = K * in_camera;
  return pixel.head<2>() / pixel.z();
}

void CameraRendererOptions::check() const {
  if (max_geoms < 100 || max_geoms > 1000000) {
    throw Error("must lie in [100, 1000000]").field("CameraRendererOptions.max_geoms");
  }
}

CameraRenderer::CameraRenderer(World& world, const CameraRendererOptions& options)
    : world_(world), options_(options) {
  options.check();
  install_mujoco_error_handlers();
  const mjModel& m = world.model();
  mujoco_ = std::make_unique<Mujoco>(m, options.max_geoms);
  geom_label_.resize(m.ngeom);
  for (int g = 0; g < m.ngeom; ++g)
    geom_label_[g] = world.segmentation_id_of_body(m.geom_bodyid[g]);
}

CameraRenderer::~CameraRenderer() {
  try {
    gl_.make_current();
  } catch (...) {  // freeing without a current context only leaks GL objects
  }
  mujoco_.reset();
}

std::vector<std::string> CameraRenderer::camera_names() const {
  std::vector<std::string> names;
  const mjModel& m = world_.model();
  for (int c = 0; c < m.ncam; ++c) {
    const char* name = mj_id2name(&m, mjOBJ_CAMERA, c);
    if (name != nullptr) names.emplace_back(name);
  }
  return names;
}

int CameraRenderer::max_width() const {
  return mujoco_->context.offWidth;
}
int CameraRenderer::max_height() const {
  return mujoco_->context.offHeight;
}

CameraImage CameraRenderer::render(const std::string& camera, const RenderRequest& request) {
  const int id = mj_name2id(&world_.model(), mjOBJ_CAMERA, camera.c_str());
  if (id < 0) {
    std::ostringstream known;
    for (const std::string& name : camera_names()) known << ' ' << name;
    throw Error("no camera named '" + camera + "' (cameras:" + known.str() + ")").field("camera");
  }
  mjvCamera view;
  mjv_defaultCamera(&view);
  view.type = mjCAMERA_FIXED;
  view.fixedcamid = id;
  return render_scene(view, nullptr, request);
}

CameraImage CameraRenderer::render(const LookAtCamera& camera, const RenderRequest& request) {
  if (!(camera.fovy_degrees > 0.0 && camera.fovy_degrees < 180.0)) {
    throw Error("must lie in (0, 180) degrees").field("LookAtCamera.fovy_degrees");
  }
  const Eigen::Vector3d offset = camera.target - camera.position;
  if (offset.norm() < 1e-6) throw Error("position and target coincide").field("LookAtCamera");
  // MuJoCo's free camera with the same view, so its depth ordering suits; the exact GL camera
  // (and the field of view) is set after the scene update.
  mjvCamera view;
  mjv_defaultCamera(&view);
  view.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) view.lookat[i] = camera.target[i];
  view.distance = offset.norm();
  view.azimuth = std::atan2(offset.y(), offset.x()) * 180.0 / M_PI;
  view.elevation = std::asin(offset.z() / offset.norm()) * 180.0 / M_PI;
  return render_scene(view, &camera, request);
}

CameraImage CameraRenderer::render_scene(mjvCamera& camera, const LookAtCamera* look_at,
                                         const RenderRequest& request) {
  const FrameStageScope stage(FrameStage::render);
  Mujoco& mj = *mujoco_;
  if (request.width < 1 || request.height < 1 || request.width > max_width() ||
      request.height > max_height()) {
    throw Error("image size " + std::to_string(request.width) + "x" +
                std::to_string(request.height) + " exceeds the off-screen buffer " +
                std::to_string(max_width()) + "x" + std::to_string(max_height()) +
                " (SceneBuildOptions.offscreen_width/height)")
        .field("RenderRequest.width");
  }
  gl_.make_current();
  const mjModel& m = world_.model();
  mjData& d = world_.data();
  mjv_updateScene(&m, &d, &mj.option, nullptr, &camera, mjCAT_ALL, &mj.scene);
  if (look_at != nullptr) set_look_at(mj.scene, *look_at);
  // segids index the scene's geoms as mjv_updateScene made them, also after hide_robot drops some.
  const int scene_geoms = mj.scene.ngeom;
  if (request.hide_robot) remove_robot_geoms(mj.scene, geom_label_);
  if (request.only_label >= 0) keep_only_label(mj.scene, geom_label_, request.only_label);
  if (options_.quality == RenderQuality::speed && options_.cull_outside_view)
    cull_outside_view(mj.scene, m, mjv_averageCamera(&mj.scene.camera[0], &mj.scene.camera[1]),
                      request.width, request.height);
  mjr_setBuffer(mjFB_OFFSCREEN, &mj.context);
  const int w = request.width;
  const int h = request.height;
  const mjrRect viewport{0, 0, w, h};
  mj.pixels.resize(static_cast<size_t>(3) * w * h);
  if (request.depth) mj.depth.resize(static_cast<size_t>(w) * h);

  CameraImage image;
  image.time = d.time;
  if (request.rgb) {
    set_flags(mj.scene, options_.quality, false);
    mjr_render(viewport, &mj.scene, &mj.context);
    mjr_readPixels(mj.pixels.data(), request.depth ? mj.depth.data() : nullptr, viewport,
                   &mj.context);
    cv::Mat bottom_up(h, w, CV_8UC3, mj.pixels.data());
    cv::flip(bottom_up, image.rgb, 0);
    cv::cvtColor(image.rgb, image.rgb, cv::COLOR_RGB2BGR);
  }

  // The camera MuJoCo used (the mean of its stereo pair), for K, the pose and the depth scale.
  const mjvGLCamera gl = mjv_averageCamera(&mj.scene.camera[0], &mj.scene.camera[1]);
  const double near = gl.frustum_near;
  const double far = gl.frustum_far;
  image.near = near;
  image.far = far;
  // mjr_render widens the frustum to the viewport's aspect: half width = aspect · half height.
  const double f = h * near / (gl.frustum_top - gl.frustum_bottom);
  image.K << f, 0, w / 2.0 - f * gl.frustum_center / near,                      //
      0, f, h / 2.0 + f * (gl.frustum_top + gl.frustum_bottom) / (2.0 * near),  //
      0, 0, 1;
  const Eigen::Vector3d forward =
      Eigen::Vector3d(gl.forward[0], gl.forward[1], gl.forward[2]).normalized();
  const Eigen::Vector3d up = Eigen::Vector3d(gl.up[0], gl.up[1], gl.up[2]).normalized();
  Eigen::Matrix3d rotation;
  rotation.col(0) = forward.cross(up).normalized();          // image x: right
  rotation.col(2) = forward;                                 // optical axis
  rotation.col(1) = rotation.col(2).cross(rotation.col(0));  // image y: down
  image.world_from_camera.linear() = rotation;
  image.world_from_camera.translation() = Eigen::Vector3d(gl.pos[0], gl.pos[1], gl.pos[2]);

  if (request.depth && request.rgb) {
    cv::Mat raw(h, w, CV_32F, mj.depth.data());
    cv::Mat flipped;
    cv::flip(raw, flipped, 0);
    image.depth.create(h, w, CV_32F);
    const double ratio = 1.0 - near / far;
    flipped.forEach<float>([&](float& value, const int* position) {
      image.depth.at<float>(position[0], position[1]) =
          static_cast<float>(near / (1.0 - value * ratio));
    });
  }

  if (request.segmentation) {
    if (request.segmentation_max_distance_m > 0.0)
      cull_farther_than(mj.scene, m, Eigen::Vector3d(gl.pos[0], gl.pos[1], gl.pos[2]),
                        request.segmentation_max_distance_m);
    set_flags(mj.scene, options_.quality, true);
    mjr_render(viewport, &mj.scene, &mj.context);
    mjr_readPixels(mj.pixels.data(), nullptr, viewport, &mj.context);
    set_flags(mj.scene, options_.quality, false);
    mj.label_of_segid.assign(scene_geoms + 1, 0);  // index segid + 1; 0 is the background
    for (int i = 0; i < mj.scene.ngeom; ++i) {
      const mjvGeom& geom = mj.scene.geoms[i];
      if (geom.segid >= 0 && geom.segid < scene_geoms && geom.objtype == mjOBJ_GEOM &&
          geom.objid >= 0 && geom.objid < m.ngeom) {
        mj.label_of_segid[geom.segid + 1] = geom_label_[geom.objid];
      }
    }
    image.segmentation.create(h, w, CV_32S);
    const int count = static_cast<int>(mj.label_of_segid.size());
    for (int row = 0; row < h; ++row) {
      const unsigned char* source = mj.pixels.data() + static_cast<size_t>(3) * w * (h - 1 - row);
      int* target = image.segmentation.ptr<int>(row);
      for (int col = 0; col < w; ++col) {
        const int packed =
            source[3 * col] | (source[3 * col + 1] << 8) | (source[3 * col + 2] << 16);
        target[col] = packed < count ? mj.label_of_segid[packed] : 0;
      }
    }
  }
  return image;
}

}  // namespace icub::sim
