// Google Benchmark of the twin's rendering and physics on the default table-top scene (full
// robot + table + five objects), speed mode, left eye. `icub-twin bench render` gives the same
// figures as JSON; this program gives Google Benchmark's statistics (--benchmark_repetitions...).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "sim/model/robot_fragment.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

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

// Where the physics time goes: MuJoCo's per-stage timers (they run only while mjcb_time is set),
// as fractions of mj_step, plus the mean number of contacts and constraint rows per step.
double steady_microseconds() {
  return std::chrono::duration<double, std::micro>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void BM_PhysicsBreakdown(benchmark::State& state) {
  World& world = *Fixture::get().world;
  mjData& data = world.data();
  mjcb_time = [] { return static_cast<mjtNum>(steady_microseconds()); };
  for (mjTimerStat& timer : data.timer) timer = {};
  double contacts = 0, constraints = 0;
  int steps = 0;
  for (auto _ : state) {
    world.step(100);
    contacts += data.ncon;
    constraints += data.nefc;
    ++steps;
  }
  mjcb_time = nullptr;
  const double step = data.timer[mjTIMER_STEP].duration;
  auto fraction = [&](int timer) { return step > 0 ? data.timer[timer].duration / step : 0.0; };
  state.counters["collision"] = fraction(mjTIMER_POS_COLLISION);
  state.counters["make_constraint"] = fraction(mjTIMER_POS_MAKE);
  state.counters["project"] = fraction(mjTIMER_POS_PROJECT);
  state.counters["kinematics"] = fraction(mjTIMER_POS_KINEMATICS);
  state.counters["inertia"] = fraction(mjTIMER_POS_INERTIA);
  state.counters["solver"] = fraction(mjTIMER_CONSTRAINT);
  state.counters["contacts"] = steps > 0 ? contacts / steps : 0.0;
  state.counters["constraint_rows"] = steps > 0 ? constraints / steps : 0.0;
  state.counters["solver_iterations"] = data.solver_iter;
  // mj_step's own time per step; the rest of the wall time per step is the World's gravity
  // compensation and bookkeeping.
  state.counters["mj_step_us"] =
      steps > 0 ? data.timer[mjTIMER_STEP].duration / (100.0 * steps) : 0.0;
}
BENCHMARK(BM_PhysicsBreakdown)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
