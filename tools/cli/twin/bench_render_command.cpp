// `icub-twin bench render`: rendering and physics speed of a scene (default: the table-top with
// the full robot and five objects), speed mode, left eye.
//   frames/s of RGB at 160×160, 320×240, 640×480, and of RGB + depth + segmentation;
//   physics real-time factor = simulated seconds / wall seconds of mj_step.
// JSON (--json): {"rgb_fps": {"160x160": f, ...}, "rgb_depth_seg_fps": {...},
//                 "physics_realtime_factor": r, "scene": "...", "gl_renderer": "...",
//                 "physics_realtime_factor_cpu": r (per CPU second), "load_average": l}
// On a shared machine the wall-clock figures fall with the load; the CPU-time factor does not.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "sim/model/robot_fragment.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/runtime/camera_renderer.hpp"
#include "sim/runtime/world.hpp"

namespace icub::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchRenderArguments {
  std::string scene = sim::default_scene_path();
  std::string json;
  double seconds = 1.5;  // measuring time per figure
};

// CPU time of this thread: physics is single-threaded, so this does not depend on the machine's
// load, unlike the wall clock.
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Frames per second of one request, measured for about `budget` seconds after a warm-up.
double frames_per_second(sim::CameraRenderer& renderer, const sim::RenderRequest& request,
                         double budget) {
  for (int i = 0; i < 3; ++i) renderer.render(sim::kLeftEyeCamera, request);
  int frames = 0;
  const auto start = Clock::now();
  do {
    renderer.render(sim::kLeftEyeCamera, request);
    ++frames;
  } while (seconds_since(start) < budget || frames < 10);
  return frames / seconds_since(start);
}

void run_bench_render(const BenchRenderArguments& args) {
  if (!(args.seconds > 0.0 && args.seconds <= 60.0))
    throw usage_error("must lie in (0, 60]", "--seconds");
  const sim::SceneSpec spec = sim::load_scene_spec(args.scene);
  sim::World world(spec, {.quality = sim::RenderQuality::speed});
  world.step_for(0.2);  // objects settle: contacts as in use
  sim::CameraRenderer renderer(world, {.quality = sim::RenderQuality::speed});
  nlohmann::json result;
  result["scene"] = args.scene;
  result["gl_renderer"] = renderer.gl_renderer();
  const std::pair<int, int> sizes[] = {{160, 160}, {320, 240}, {640, 480}};
  for (const auto& [width, height] : sizes) {
    const std::string key = std::to_string(width) + "x" + std::to_string(height);
    const double rgb =
        frames_per_second(renderer, {.width = width, .height = height}, args.seconds);
    const double all = frames_per_second(
        renderer, {.width = width, .height = height, .depth = true, .segmentation = true},
        args.seconds);
    result["rgb_fps"][key] = rgb;
    result["rgb_depth_seg_fps"][key] = all;
    std::cout << "left eye " << key << ": " << rgb << " frames/s RGB, " << all
              << " frames/s RGB + depth + segmentation\n";
  }
  const double simulated_start = world.time();
  const double cpu_start = thread_cpu_seconds();
  const auto start = Clock::now();
  do {
    world.step(100);
  } while (seconds_since(start) < args.seconds);
  const double factor = (world.time() - simulated_start) / seconds_since(start);
  const double cpu_factor = (world.time() - simulated_start) / (thread_cpu_seconds() - cpu_start);
  result["physics_realtime_factor"] = factor;
  result["physics_realtime_factor_cpu"] = cpu_factor;
  double load[1] = {0.0};
  if (getloadavg(load, 1) == 1) result["load_average"] = load[0];
  std::cout << "physics: " << factor << "x real time (" << cpu_factor
            << "x per second of CPU time; load average " << load[0] << "; " << world.model().nbody
            << " bodies, " << world.model().nv << " dofs, time step " << world.timestep() << " s)\n"
            << "scene " << args.scene << ", " << renderer.gl_renderer() << '\n';
  if (!args.json.empty()) icub::write_file_atomically(args.json, result.dump(2) + "\n");
}

void register_bench_render_command(CLI::App& app) {
  auto args = std::make_shared<BenchRenderArguments>();
  auto* command = bench_command(app).add_subcommand(
      "render",
      "Frames/s of left-eye rendering (RGB, and RGB + depth + segmentation) at 160x160, 320x240\n"
      "and 640x480 in speed mode, and the physics real-time factor, on the table-top scene.");
  command->add_option("--scene", args->scene, "Scene file (YAML)")
      ->capture_default_str()
      ->check(input_file());
  command->add_option("--json", args->json, "Write the figures as JSON to this file")
      ->check(output_file());
  command->add_option("--seconds", args->seconds, "Measuring time per figure")
      ->capture_default_str();
  command->callback([args] { run_bench_render(*args); });
}

const CommandRegistration registration{"bench render", register_bench_render_command};

}  // namespace
}  // namespace icub::cli
