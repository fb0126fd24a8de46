// Motion blur: a moving object's edge spreads over about (image speed × exposure) pixels, a
// static scene is rendered once per exposure, interpolated states, the world's kinematic state.
#include "sim/camera/motion_blur.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "sim/camera/camera_sensor.hpp"
#include "sim/camera/eye_cameras.hpp"
#include "sim/model/scene_builder.hpp"

namespace icub::sim {
namespace {

constexpr double kDistance = 0.5;   // camera to the box, m
constexpr double kHalfSide = 0.04;  // the box's half side, m
const Eigen::Vector3d kBox(0.5, 0.0, 1.2);

// A white mocap box half a metre in front of a fixed camera "cam" (fovy 50°, looking along +x
// at its height), the room behind it.
std::unique_ptr<World> box_world() {
  SceneSpec spec;
  spec.robot.enabled = false;
  spec.table.enabled = false;
  BuiltScene built = build_scene(spec, {});
  std::ostringstream body;
  body << "<body name=\"slider\" mocap=\"true\" pos=\"" << kBox.transpose()
       << "\"><geom type=\"box\" size=\"" << kHalfSide << ' ' << kHalfSide << ' ' << kHalfSide
       << "\" rgba=\"1 1 1 1\" contype=\"0\" conaffinity=\"0\"/></body>\n"
       << "<camera name=\"cam\" fovy=\"50\" pos=\"" << kBox.x() - kDistance << " 0 " << kBox.z()
       << "\" xyaxes=\"0 -1 0 0 0 1\"/>\n";
  built.fragment.worldbody += body.str();
  return std::make_unique<World>(std::move(built));
}

void move_box(World& world, double y) {
  const int mocap = world.model().body_mocapid[world.body_id("slider")];
  world.data().mocap_pos[3 * mocap + 1] = y;
  world.update_positions();
}

ViewSample view(const World& world, const CameraImage& image) {
  ViewSample v;
  v.world_from_camera = image.world_from_camera;
  v.object_centre = world.body_pose("slider").position;
  v.object_radius = std::sqrt(3.0) * kHalfSide;
  return v;
}

// Green of one row of a linear image.
std::vector<double> row_of(const cv::Mat& light, int row) {
  std::vector<double> values(light.cols);
  for (int c = 0; c < light.cols; ++c) values[c] = light.at<cv::Vec3f>(row, c)[1];
  return values;
}

// Pixels between 10% and 90% of the way from `outside` to `inside` in [from, to).
int transition_width(const std::vector<double>& row, int from, int to, double inside,
                     double outside) {
  int count = 0;
  for (int c = std::max(0, from); c < std::min<int>(to, row.size()); ++c) {
    const double t = (row[c] - outside) / (inside - outside);
    if (t > 0.1 && t < 0.9) ++count;
  }
  return count;
}

TEST(MotionBlur, MovingEdgeSpreadsOverSpeedTimesExposureAndStaticRendersOnce) {
  auto world = box_world();
  CameraRenderer renderer(*world);
  const RenderRequest request{.width = 320, .height = 240};
  const KinematicState before = world->kinematic_state();
  const CameraImage still = renderer.render("cam", request);
  const ViewSample before_view = view(*world, still);
  const double focal = still.K(0, 0);
  // The box moves 0.04 m sideways (image +x: world −y for this camera) between two frames.
  const double shift = 0.04;
  move_box(*world, -shift);
  const CameraImage now_image = renderer.render("cam", request);
  const ViewSample now_view = view(*world, now_image);
  const double image_shift = focal * shift / kDistance;  // ≈ 20 px
  EXPECT_NEAR(image_motion_px(before_view, now_view, focal), image_shift, 0.5);
  EXPECT_EQ(image_motion_px(now_view, now_view, focal), 0.0);

  const double fraction = 0.5;  // exposure = half the frame interval
  const double blur = fraction * image_shift;
  const MotionBlurOptions options;
  const int subframes = subframe_count(blur, options);
  EXPECT_EQ(subframes, options.max_subframes);
  const cv::Mat current = CameraSensor::linear_from_render(now_image.rgb);
  const cv::Mat blurred =
      render_exposure(*world, renderer, "cam", current, before, fraction, subframes);
  // The world is back where it was.
  EXPECT_NEAR(world->body_pose("slider").position.y(), -shift, 1e-12);

  // The box's right edge in the current image, and the light on either side of it.
  const int row = 120;
  const std::vector<double> sharp = row_of(current, row), smeared = row_of(blurred, row);
  const double edge =
      now_image
          .project(world->body_pose("slider").position + Eigen::Vector3d(-kHalfSide, -kHalfSide, 0))
          .x();
  const double inside = sharp[static_cast<int>(edge) - 8],
               outside = sharp[static_cast<int>(edge) + 4];
  ASSERT_GT(inside - outside, 0.1) << "the box must stand out from the room";
  const int window_from = static_cast<int>(edge - blur) - 6, window_to = static_cast<int>(edge) + 4;
  EXPECT_LE(transition_width(sharp, window_from, window_to, inside, outside), 2);
  const int spread = transition_width(smeared, window_from, window_to, inside, outside);
  EXPECT_NEAR(spread, 0.8 * blur, 0.25 * blur + 2.0) << "blur " << blur << " px";

  // A static scene: one render per exposure; a moving one: sub-frames.
  EyeCameras cameras;
  cameras.start(CameraSensorParameters{}, 5, 1.0, 1.0);
  for (int frame = 0; frame < 3; ++frame) {
    const CameraImage image = renderer.render("cam", request);
    cameras.expose(0, *world, renderer, "cam", image, view(*world, image), 0.05);
    cameras.finish_frame(*world);
    EXPECT_EQ(cameras.last_renders(0), 1) << "frame " << frame;
  }
  move_box(*world, 0.0);
  const CameraImage moved = renderer.render("cam", request);
  cameras.expose(0, *world, renderer, "cam", moved, view(*world, moved), 0.05);
  EXPECT_GT(cameras.last_renders(0), 1);
}

TEST(MotionBlur, SubframeCountFollowsTheMotion) {
  const MotionBlurOptions options;
  EXPECT_EQ(subframe_count(0.0, options), 1);
  EXPECT_EQ(subframe_count(0.49, options), 1);
  EXPECT_EQ(subframe_count(0.6, options), 2);
  EXPECT_EQ(subframe_count(2.5, options), 4);
  EXPECT_EQ(subframe_count(100.0, options), options.max_subframes);
  EXPECT_EQ(subframe_count(std::nan(""), options), 1);
  MotionBlurOptions bad;
  bad.max_subframes = 0;
  EXPECT_THROW(bad.check(), Error);
}

TEST(MotionBlur, InterpolatedStatesAndKinematicStateRoundTrip) {
  auto world = box_world();
  const KinematicState a = world->kinematic_state();
  move_box(*world, -0.1);
  const int mocap = world->model().body_mocapid[world->body_id("slider")];
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  world->data().mocap_quat[4 * mocap + 0] = turned.w();
  world->data().mocap_quat[4 * mocap + 3] = turned.z();
  const KinematicState b = world->kinematic_state();
  const KinematicState half = interpolate_state(world->model(), a, b, 0.5);
  EXPECT_NEAR(half.mocap_pos[3 * mocap + 1], -0.05, 1e-12);
  const Eigen::Quaterniond q(half.mocap_quat[4 * mocap], half.mocap_quat[4 * mocap + 1],
                             half.mocap_quat[4 * mocap + 2], half.mocap_quat[4 * mocap + 3]);
  EXPECT_NEAR(q.angularDistance(Eigen::Quaterniond::Identity()), 0.5, 1e-9);
  // Setting a state and back gives the same positions, bit for bit.
  const Eigen::Vector3d where = (world->update_positions(), world->body_pose("slider").position);
  world->set_kinematic_state(half);
  EXPECT_NEAR(world->body_pose("slider").position.y(), -0.05, 1e-12);
  world->set_kinematic_state(b);
  EXPECT_EQ(world->body_pose("slider").position, where);
  KinematicState wrong = b;
  wrong.qpos.push_back(0.0);
  EXPECT_THROW(world->set_kinematic_state(wrong), Error);
}

}  // namespace
}  // namespace icub::sim
