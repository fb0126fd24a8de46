// Google Benchmark of the twin's rendering and physics on the default table-top scene (full
// robot + table + five objects), speed mode, left eye. `icub-twin bench render` gives the same
// figures as JSON; this program gives Google Benchmark's statistics (--benchmark_repetitions...).
#include <benchmark/benchmark.h>

#include <memory>

#include "sim/camera_renderer.hpp"
#include "sim/robot_mjcf.hpp"
#include "sim/scene_spec.hpp"
#include "sim/world.hpp"

namespace {

using namespace icub::sim;

// One world and renderer for all benchmarks (building them takes longer than the measurements).
struct Fixture {
  std::unique_ptr<World> world;
  std::unique_ptr<CameraRenderer> renderer;

  static Fixture& get() {
    static Fixture fixture = [] {
      Fixture f;
      f.world = std::make_unique<World>(load_scene_spec(default_scene_path()));
      f.world->step_for(0.2);
      f.renderer = std::make_unique<CameraRenderer>(*f.world);
      return f;
    }();
    return fixture;
  }
};

void render_left_eye(benchmark::State& state, bool depth_and_segmentation) {
  Fixture& fixture = Fixture::get();
  const RenderRequest request{.width = static_cast<int>(state.range(0)),
                              .height = static_cast<int>(state.range(1)),
                              .depth = depth_and_segmentation,
                              .segmentation = depth_and_segmentation};
  for (auto _ : state) {
    CameraImage image = fixture.renderer->render(kLeftEyeCamera, request);
    benchmark::DoNotOptimize(image.rgb.data);
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderRgb(benchmark::State& state) {
  render_left_eye(state, false);
}
void BM_RenderRgbDepthSegmentation(benchmark::State& state) {
  render_left_eye(state, true);
}
BENCHMARK(BM_RenderRgb)->Args({160, 160})->Args({320, 240})->Args({640, 480})->UseRealTime();
BENCHMARK(BM_RenderRgbDepthSegmentation)
    ->Args({160, 160})
    ->Args({320, 240})
    ->Args({640, 480})
    ->UseRealTime();

// Physics: 100 steps per iteration; counter "realtime_factor" = simulated / wall seconds.
void BM_Physics100Steps(benchmark::State& state) {
  World& world = *Fixture::get().world;
  for (auto _ : state) world.step(100);
  state.counters["realtime_factor"] =
      benchmark::Counter(100.0 * world.timestep() * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Physics100Steps)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
