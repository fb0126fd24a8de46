// `icub-twin render`: one off-screen frame of a scene from an eye (or any model camera), with
// optional depth and segmentation images.
//
// Output formats:
//   --out           8-bit colour PNG (what the eye sees);
//   --depth         16-bit grey PNG, millimetres along the optical axis (0..65535; saturates);
//   --segmentation  8-bit colour PNG, one colour per segmentation id
//   (sim/objects/object_catalogue.hpp:
//                   0 background = black, 1 robot, 2 table, 3 room and clutter, objects ≥ 10);
//                   id k > 0 has hue (k · 0.618034 mod 1) · 360°, saturation 0.8, value 0.95.
//                   The ids present are listed on stdout.
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/objects/object_catalogue.hpp"
#include "sim/objects/user_objects.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::cli {
namespace {

struct RenderArguments {
  std::string scene = sim::default_scene_path();
  std::string camera = "left";
  std::string out;
  std::string depth;
  std::string segmentation;
  int width = 0;  // 0: the scene's eye-camera size
  int height = 0;
  std::string look_at;  // "X,Y,Z": the robot fixates this point before the frame
  bool quality = false;
  double settle = 0.5;  // seconds of physics before the frame (objects come to rest)
  std::string objects;  // a user-object folder whose objects the scene may name
};

Eigen::Vector3d parse_point(const std::string& text, const std::string& flag) {
  std::stringstream in(text);
  Eigen::Vector3d point;
  char comma1 = 0, comma2 = 0;
  if (!(in >> point.x() >> comma1 >> point.y() >> comma2 >> point.z()) || comma1 != ',' ||
      comma2 != ',' || !(in >> std::ws).eof() || !point.allFinite()) {
    throw usage_error("expected X,Y,Z in metres, got '" + text + "'", flag);
  }
  return point;
}

std::string camera_name(const std::string& camera) {
  if (camera == "left") return "left_eye";
  if (camera == "right") return "right_eye";
  return camera;
}

cv::Vec3b id_colour(int id) {
  if (id == 0) return {0, 0, 0};
  const double hue = std::fmod(id * 0.618034, 1.0) * 180.0;  // OpenCV hue range 0..180
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 0.8 * 255, 0.95 * 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

// Atomic, so a failure leaves nothing half-written; PNG whatever the file is called.
void write_png(const std::string& path, const cv::Mat& image, const std::string& flag) {
  try {
    write_image_atomically(path, image, ImageFormat::png, {.png_compression = kPngFastest});
  } catch (const Error& e) {
    throw Error("cannot write the PNG: " + e.message()).file(path).field(flag);
  }
}

void run_render(const RenderArguments& args) {
  if ((args.width == 0) != (args.height == 0)) {
    throw usage_error("give both --width and --height, or neither",
                      args.width == 0 ? "--width" : "--height");
  }
  if (args.settle < 0.0 || args.settle > 60.0)
    throw usage_error("must lie in [0, 60] s", "--settle");
  if (!args.objects.empty()) sim::use_user_objects(args.objects);
  sim::SceneSpec spec = sim::load_scene_spec(args.scene);
  if (!args.look_at.empty()) spec.robot.look_at = parse_point(args.look_at, "--look-at");
  const int width = args.width > 0 ? args.width : spec.robot.camera_width;
  const int height = args.height > 0 ? args.height : spec.robot.camera_height;
  sim::SceneBuildOptions build;
  build.quality = args.quality ? sim::RenderQuality::quality : sim::RenderQuality::speed;
  build.minimum_offscreen_width = std::max(width, build.minimum_offscreen_width);
  build.minimum_offscreen_height = std::max(height, build.minimum_offscreen_height);
  sim::World world(spec, build);
  world.step_for(args.settle);

  sim::CameraRenderer renderer(world, {.quality = build.quality});
  const std::string camera = camera_name(args.camera);
  const auto cameras = renderer.camera_names();
  if (std::find(cameras.begin(), cameras.end(), camera) == cameras.end()) {
    std::string known;
    for (const auto& name : cameras) known += " " + name;
    throw usage_error(
        "no camera '" + camera + "' in the scene (left, right or one of:" + known + ")",
        "--camera");
  }
  const sim::RenderRequest request{.width = width,
                                   .height = height,
                                   .depth = !args.depth.empty(),
                                   .segmentation = !args.segmentation.empty()};
  const sim::CameraImage image = renderer.render(camera, request);
  write_png(args.out, image.rgb, "--out");
  std::cout << "rendered " << camera << " " << width << "x" << height << " of scene '"
            << world.spec().name << "' (" << world.object_names().size() << " objects, "
            << (args.quality ? "quality" : "speed") << " mode, " << renderer.gl_renderer()
            << ") to " << args.out << '\n';
  std::cout << "K: fx " << image.K(0, 0) << " fy " << image.K(1, 1) << " cx " << image.K(0, 2)
            << " cy " << image.K(1, 2) << "; camera at ("
            << image.world_from_camera.translation().transpose() << ") looking along ("
            << image.world_from_camera.linear().col(2).transpose() << ")\n";
  if (request.depth) {
    cv::Mat millimetres;
    image.depth.convertTo(millimetres, CV_16U, 1000.0);  // saturates at 65.535 m
    write_png(args.depth, millimetres, "--depth");
    std::cout << "depth (16-bit millimetres) to " << args.depth << '\n';
  }
  if (request.segmentation) {
    std::map<int, int> area;
    cv::Mat colours(image.segmentation.size(), CV_8UC3);
    for (int r = 0; r < colours.rows; ++r) {
      for (int c = 0; c < colours.cols; ++c) {
        const int id = image.segmentation.at<int>(r, c);
        ++area[id];
        colours.at<cv::Vec3b>(r, c) = id_colour(id);
      }
    }
    write_png(args.segmentation, colours, "--segmentation");
    std::cout << "segmentation to " << args.segmentation << "; ids (pixels):";
    const auto& catalogue = sim::ObjectCatalogue::builtin();
    for (const auto& [id, pixels] : area) {
      std::string name = id == 0   ? "background"
                         : id == 1 ? "robot"
                         : id == 2 ? "table"
                         : id == 3 ? "room"
                                   : "";
      if (name.empty()) {
        try {
          name = catalogue.by_id(id).name;
        } catch (const Error&) {
          name = "?";
        }
      }
      std::cout << ' ' << id << ' ' << name << " (" << pixels << ")";
    }
    std::cout << '\n';
  }
}

void register_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArguments>();
  auto* command = app.add_subcommand(
      "render",
      "Render one off-screen frame of a scene from an eye camera (RGB, optional depth in 16-bit\n"
      "millimetres and colour-coded segmentation ids). The default scene is the table-top with\n"
      "five objects and the robot looking at the table.");
  command->add_option("--scene", args->scene, "Scene file (YAML, models/scenes/)")
      ->capture_default_str()
      ->check(input_file());
  command->add_option("--objects", args->objects,
                      "A folder of your own objects the scene may name (docs/objects.md)");
  command->add_option("--camera", args->camera, "left, right or a model camera name")
      ->capture_default_str();
  command->add_option("--out", args->out, "Colour image to write (PNG)")
      ->required()
      ->check(output_file());
  command->add_option("--depth", args->depth, "Also write depth, 16-bit millimetres (PNG)")
      ->check(output_file());
  command->add_option("--segmentation", args->segmentation, "Also write colour-coded ids (PNG)")
      ->check(output_file());
  command->add_option("--width", args->width, "Image width (default: the scene's eye camera)")
      ->check(CLI::Range(16, 4096));
  command->add_option("--height", args->height, "Image height (default: the scene's eye camera)")
      ->check(CLI::Range(16, 4096));
  command->add_option("--look-at", args->look_at, "X,Y,Z: the robot fixates this world point (m)");
  command->add_flag("--quality", args->quality, "Shadows, reflections, multisampling (slower)");
  command->add_option("--settle", args->settle, "Seconds of physics before the frame")
      ->capture_default_str();
  command->callback([args] { run_render(*args); });
}

const CommandRegistration registration{"render", register_render_command};

}  // namespace
}  // namespace icub::cli
