// The lab builds and renders: furniture pixels are labelled `room`, a lit monitor screen is
// brighter than the wall around it, the day changes the lab (and the same day repeats it), and
// photos become posters (the poster's mean colour follows the photo; bad directories refused).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "sim/exploration/acquisition_day.hpp"
#include "sim/lab/lab_day.hpp"
#include "sim/lab/lab_photos.hpp"
#include "sim/model/scene_builder.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {
namespace {

namespace fs = std::filesystem;

// A robot-less room with one desk, a monitor on it and a poster on the front wall behind them.
SceneSpec small_lab() {
  SceneSpec spec;
  spec.robot.enabled = false;
  spec.table.enabled = false;
  spec.room.half_extent = 3.0;
  spec.room.walls = {{0.5, 0.5, 0.5}, "plain", 1.0};
  LabProp desk{.kind = LabPropKind::desk, .name = "desk", .position = {2.0, 0.0}};
  LabProp monitor{.kind = LabPropKind::monitor, .name = "monitor", .position = {2.1, 0.0}};
  monitor.screen = LabScreen::desktop;
  LabProp poster{.kind = LabPropKind::poster, .name = "poster", .wall = LabWall::front, .at = 1.0};
  poster.height = 1.3;
  poster.size = {0.8, 0.8};
  spec.lab.props = {desk, monitor, poster};
  return spec;
}

// From behind the robot's place, looking at the monitor.
const LookAtCamera kView{
    .position = {0.0, 0.0, 1.2}, .target = {2.1, 0.3, 1.0}, .fovy_degrees = 50};

double mean_grey(const cv::Mat& bgr, const cv::Mat& mask) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return cv::mean(grey, mask)[0];
}

// The pixels where a world point's neighbourhood (± half_px) projects.
cv::Rect around(const CameraImage& image, const Eigen::Vector3d& point, int half_px) {
  const Eigen::Vector2d uv = image.project(point);
  return cv::Rect(int(uv.x()) - half_px, int(uv.y()) - half_px, 2 * half_px, 2 * half_px) &
         cv::Rect(0, 0, image.rgb.cols, image.rgb.rows);
}

TEST(LabScene, FurnitureIsRoomAndTheScreenIsLit) {
  World world(small_lab());
  CameraRenderer renderer(world);
  const CameraImage image =
      renderer.render(kView, {.width = 320, .height = 240, .segmentation = true});
  // Every rendered pixel is the room (walls, floor, furniture) or the background above the walls.
  cv::Mat room = image.segmentation == segmentation_id::room;
  EXPECT_GT(cv::countNonZero(room), image.rgb.total() / 2);
  // The monitor's screen centre (0.74 desk + 0.1 neck + 0.18 half screen) is room and bright.
  const cv::Rect screen = around(image, {2.115, 0.0, 1.02}, 6);
  ASSERT_FALSE(screen.empty());
  EXPECT_EQ(cv::countNonZero(room(screen)), screen.area());
  const cv::Rect wall = around(image, {3.0, -0.9, 1.6}, 6);  // the bare front wall
  ASSERT_FALSE(wall.empty());
  const double screen_grey = mean_grey(image.rgb(screen), cv::Mat());
  const double wall_grey = mean_grey(image.rgb(wall), cv::Mat());
  EXPECT_GT(screen_grey, wall_grey + 20) << "screen " << screen_grey << ", wall " << wall_grey;
  // Without the props the screen's place shows the wall: the furniture is what was drawn there.
  SceneSpec bare = small_lab();
  bare.lab.props.clear();
  World bare_world(bare);
  CameraRenderer bare_renderer(bare_world);
  const CameraImage bare_image = bare_renderer.render(kView, {.width = 320, .height = 240});
  EXPECT_GT(std::abs(mean_grey(bare_image.rgb(screen), cv::Mat()) - screen_grey), 20);
}

TEST(LabScene, TheLabSceneBuildsWithinItsBudget) {
  SceneSpec spec = load_scene_spec(lab_scene_path());
  const BuiltScene built = build_scene(spec, {});
  const ModelPtr model = compile_scene(built);
  int lab_geoms = 0;
  for (int g = 0; g < model->ngeom; ++g) {
    const char* name = mj_id2name(model.get(), mjOBJ_GEOM, g);
    if (name && std::string(name).starts_with("lab_")) ++lab_geoms;
  }
  EXPECT_GT(lab_geoms, 60);
  EXPECT_LT(lab_geoms, 400);  // "a few hundred geoms"
  EXPECT_LE(model->nlight, static_cast<int>(kMaxSceneLights));
}

TEST(LabScene, DaysChangeTheLabAndRepeat) {
  const SceneSpec lab = load_scene_spec(lab_scene_path());
  AcquisitionDay day1, day2;
  day1.index = 1;
  day1.seed = 101;
  day2.index = 2;
  day2.seed = 202;
  SceneSpec a = lab, b = lab, again = lab;
  apply_lab_day(a, day1);
  apply_lab_day(b, day2);
  apply_lab_day(again, day1);
  auto describe = [](const SceneSpec& s) {
    std::ostringstream out;
    for (const LabProp& p : s.lab.props)
      out << p.name << ' ' << p.position.transpose() << ' ' << p.yaw.value_or(99) << ' ' << p.on
          << ' ' << p.seed << ' ' << p.photo << ' ' << p.intensity << ' '
          << p.light_colour.transpose() << ' '
          << p.light_direction.value_or(Eigen::Vector3d::Zero()).transpose() << '\n';
    return out.str();
  };
  EXPECT_EQ(describe(a), describe(again));
  EXPECT_NE(describe(a), describe(b));
  EXPECT_NO_THROW(a.check());
  EXPECT_NO_THROW(b.check());
  // The chairs move, the daylight changes, a poster changes.
  auto find = [](const SceneSpec& s, const std::string& name) {
    for (const LabProp& p : s.lab.props)
      if (p.name == name) return p;
    throw Error("no prop " + name);
  };
  EXPECT_NE(find(a, "chair_left").position, find(b, "chair_left").position);
  EXPECT_NE(find(a, "window").light_colour, find(b, "window").light_colour);
  EXPECT_NE(find(a, "poster_a").seed, find(b, "poster_a").seed);
  // apply_day carries the lab day (and the photos of the day).
  day1.backgrounds = "/some/photos";
  const SceneSpec through_day = apply_day(lab, day1);
  EXPECT_EQ(through_day.lab.photos, "/some/photos");
  EXPECT_EQ(find(through_day, "chair_left").position, find(a, "chair_left").position);
  // Rendered, the two days differ (the same day renders the same).
  SceneSpec view_a = a, view_b = b;
  view_a.robot.enabled = view_b.robot.enabled = false;
  World world_a(view_a), world_b(view_b);
  CameraRenderer render_a(world_a), render_b(world_b);
  const LookAtCamera camera{
      .position = {0.0, 0.0, 1.3}, .target = {3.0, 0.0, 1.2}, .fovy_degrees = 60};
  const cv::Mat image_a = render_a.render(camera, {.width = 160, .height = 120}).rgb;
  const cv::Mat image_b = render_b.render(camera, {.width = 160, .height = 120}).rgb;
  EXPECT_GT(cv::norm(image_a, image_b, cv::NORM_L1) / image_a.total(), 2.0);
}

class LabPhotos : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        fs::temp_directory_path() /
        ("lab_photos_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  fs::path directory_;
};

TEST_F(LabPhotos, APhotoBecomesThePoster) {
  // A large pure-red photo: downsized on loading, hung as the poster.
  cv::Mat red(900, 1200, CV_8UC3, cv::Scalar(20, 20, 230));
  ASSERT_TRUE(cv::imwrite((directory_ / "red.png").string(), red));
  const cv::Mat loaded = load_lab_photo(directory_ / "red.png");
  EXPECT_EQ(std::max(loaded.cols, loaded.rows), kLabPhotoSide);
  SceneSpec spec = small_lab();
  const Eigen::Vector3d poster_centre(3.0, 1.0, 1.3);
  const LookAtCamera camera{
      .position = {0.5, 0.5, 1.3}, .target = poster_centre, .fovy_degrees = 30};
  World procedural_world(spec);
  CameraRenderer procedural(procedural_world);
  const CameraImage before = procedural.render(camera, {.width = 160, .height = 120});
  spec.lab.photos = directory_.string();
  World world(spec);
  CameraRenderer renderer(world);
  const CameraImage after = renderer.render(camera, {.width = 160, .height = 120});
  const cv::Rect poster = around(after, poster_centre, 10);
  const cv::Scalar mean = cv::mean(after.rgb(poster));
  EXPECT_GT(mean[2], mean[1] + 60) << mean;  // red dominates (BGR)
  EXPECT_GT(mean[2], mean[0] + 60) << mean;
  const cv::Scalar mean_before = cv::mean(before.rgb(poster));
  EXPECT_GT(std::abs(mean[2] - mean_before[2]) + std::abs(mean[1] - mean_before[1]), 30);
}

TEST_F(LabPhotos, BadDirectoriesAndFilesAreRefusedByName) {
  auto message = [](const fs::path& directory) {
    try {
      check_lab_photos(directory);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const fs::path missing = directory_ / "missing";
  EXPECT_NE(message(missing).find(missing.string()), std::string::npos) << message(missing);
  EXPECT_NE(message(directory_).find("no PNG or JPEG photo"), std::string::npos);
  std::ofstream(directory_ / "notes.txt") << "not a photo";
  EXPECT_NE(message(directory_).find("notes.txt"), std::string::npos) << message(directory_);
  fs::remove(directory_ / "notes.txt");
  std::ofstream(directory_ / "broken.jpg") << "this is no JPEG";
  EXPECT_NE(message(directory_).find("broken.jpg"), std::string::npos) << message(directory_);
  fs::remove(directory_ / "broken.jpg");
  // A header declaring a huge image is refused before decoding.
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\xff\xff\0\0\xff\xff\x08\x02\0\0\0", 29);
  std::ofstream(directory_ / "huge.png", std::ios::binary) << png;
  EXPECT_NE(message(directory_).find("too large"), std::string::npos) << message(directory_);
  fs::remove(directory_ / "huge.png");
  // A scene naming a missing photo directory fails to build, naming it.
  SceneSpec spec = small_lab();
  spec.lab.photos = missing.string();
  try {
    build_scene(spec, {});
    FAIL() << "a missing photo directory was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace icub::sim
