// Google Benchmark of robot-mode frames (sim/exploration/robot_session.hpp) at 320×240, 20 frames
// per simulated second: each iteration is one next_frame — 25 physics steps with the arm, hand and
// gaze controllers, the RGB and segmentation passes, the robot-hidden segmentation pass for the
// visible fraction, the day's camera effects, the kinematic box and the 160×160 crop. The
// session (scene build, compile, hand-over) is set up once, outside the timing; when it ends a
// new one with the next seed takes over (paused timing). "fps" is frames per wall-clock second,
// "cpu_fps" frames per second of process CPU time (llvmpipe's threads included), the figure
// that depends less on the other load of a shared machine.
#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>

#include "sim/exploration/robot_session.hpp"

namespace {

using namespace icub::sim;

std::unique_ptr<RobotSession> new_session(const char* object, std::uint64_t seed) {
  return std::make_unique<RobotSession>(
      RobotSessionOptions{.common = {.object = object, .seed = seed, .duration_s = 10.0}});
}

void BM_RobotSessionFrame(benchmark::State& state, const char* object) {
  std::uint64_t seed = 1;
  std::unique_ptr<RobotSession> session = new_session(object, seed);
  double cpu_seconds = 0.0;
  for (auto _ : state) {
    if (session->done()) {
      state.PauseTiming();
      session = new_session(object, ++seed);
      state.ResumeTiming();
    }
    const std::clock_t start = std::clock();  // process CPU time, all threads
    Frame frame = session->next_frame();
    cpu_seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    benchmark::DoNotOptimize(frame.crop.data);
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_fps"] = cpu_seconds > 0.0 ? state.iterations() / cpu_seconds : 0.0;
}

BENCHMARK_CAPTURE(BM_RobotSessionFrame, bottle_1, "bottle_1")->UseRealTime()->MinTime(5.0);
BENCHMARK_CAPTURE(BM_RobotSessionFrame, mug_1, "mug_1")->UseRealTime()->MinTime(5.0);

}  // namespace

BENCHMARK_MAIN();
