// Google Benchmark of the eye cameras (sim/camera/): CPU per eye frame of the sensor model
// (linear light, vignetting, mosaic, noise, ADC, demosaicing, tone curve, metering) at 320×240
// and 640×480, and what the render costs with the main lights' shadows on (the sub-frames of
// motion blur cost one RGB render each): speed mode, shadows alone (shadow map 1024² or 4096²,
// no multisampling or reflections) and full quality mode, left eye of the default scene.
#include <benchmark/benchmark.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "sim/camera/camera_sensor.hpp"
#include "sim/model/robot_fragment.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/gl_context.hpp"
#include "sim/runtime/world.hpp"

namespace {

using namespace icub::sim;

void BM_CameraSensor(benchmark::State& state) {
  const cv::Size size(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  cv::Mat render(size, CV_8UC3);
  cv::randu(render, 30, 220);
  CameraSensor sensor(CameraSensorParameters{}, 1, 1.0, 1.0);
  const double focal = 219.0 * size.width / 320.0;
  for (auto _ : state) {
    cv::Mat image = sensor.capture(CameraSensor::linear_from_render(render), focal, 0.05);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_CameraSensor)->Args({320, 240})->Args({640, 480});

// The default scene built at one shadow-map size (0: none) and multisampling, rendered from the
// left eye with MuJoCo's own calls, shadows and reflections switched as asked.
struct ShadowScene {
  std::unique_ptr<World> world;
  std::unique_ptr<GlContext> gl;
  mjvScene scene{};
  mjvOption option{};
  mjrContext context{};
  mjvCamera camera{};
  std::vector<unsigned char> pixels;

  ShadowScene(int shadow_size, int samples) {
    BuiltScene built =
        build_scene(load_scene_spec(default_scene_path()), {.quality = RenderQuality::quality});
    const std::string from = "shadowsize=\"4096\" offsamples=\"4\"";
    const std::string to = "shadowsize=\"" + std::to_string(shadow_size) + "\" offsamples=\"" +
                           std::to_string(samples) + "\"";
    built.header.replace(built.header.find(from), from.size(), to);
    world = std::make_unique<World>(std::move(built));
    world->step_for(0.2);
    gl = std::make_unique<GlContext>();
    mjv_defaultScene(&scene);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
    for (int g = 0; g < mjNGROUP; ++g) option.sitegroup[g] = 0;
    mjv_makeScene(&world->model(), &scene, 5000);
    mjr_makeContext(&world->model(), &context, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    mjv_defaultCamera(&camera);
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = mj_name2id(&world->model(), mjOBJ_CAMERA, kLeftEyeCamera);
  }
  ~ShadowScene() {
    gl->make_current();
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
  void render(int width, int height, bool shadows, bool reflections) {
    gl->make_current();
    mjv_updateScene(&world->model(), &world->data(), &option, nullptr, &camera, mjCAT_ALL, &scene);
    scene.flags[mjRND_SHADOW] = shadows;
    scene.flags[mjRND_REFLECTION] = reflections;
    scene.flags[mjRND_HAZE] = 0;
    const mjrRect viewport{0, 0, width, height};
    pixels.resize(static_cast<size_t>(3) * width * height);
    mjr_render(viewport, &scene, &context);
    mjr_readPixels(pixels.data(), nullptr, viewport, &context);
  }
};

// range(2): 0 speed (no shadow map), 1 shadows 1024², 2 shadows 4096², 3 quality mode (4096²,
// 4× multisampling, reflections).
void BM_RenderShadows(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(2));
  const int shadow_size[] = {0, 1024, 4096, 4096};
  ShadowScene scene(shadow_size[mode], mode == 3 ? 4 : 0);
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  for (int i = 0; i < 3; ++i) scene.render(width, height, mode > 0, mode == 3);
  for (auto _ : state) scene.render(width, height, mode > 0, mode == 3);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderShadows)
    ->ArgsProduct({{320}, {240}, {0, 1, 2, 3}})
    ->Args({640, 480, 0})
    ->Args({640, 480, 1})
    ->Args({640, 480, 2})
    ->Args({640, 480, 3})
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
