// `icub-twin bench rehearse`: what the live view costs a real-time rehearsal. At --speed 1 the
// twin has one wall-clock second per simulated second; the live view's share of it is
// frames per second × the mean time of a live frame (both eyes rendered at 320×240 and
// JPEG-encoded, the free camera every kFreeCameraEvery-th frame); the physics' share is the
// wall time of one simulated second.
// JSON (--json): {"live_frame_ms", "eyes_only_ms", "eyes_and_free_camera_ms", "live_fps",
//                 "live_view_share", "physics_share", "frames", "load_average"}
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "cli/rehearse/live_frames.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "scenarios/rehearsal.hpp"

namespace icub::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchRehearseArguments {
  std::string scenario;
  std::string json;
  int frames = 40;
  double live_fps = 10;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void run_bench_rehearse(const BenchRehearseArguments& args) {
  if (args.frames < 1 || args.frames > 10000) throw usage_error("must lie in [1, 10000]", "frames");
  if (!(args.live_fps > 0 && args.live_fps <= 60))
    throw usage_error("must lie in (0, 60]", "live-fps");
  const std::string file = args.scenario.empty()
                               ? scenarios::shipped_scenarios_directory() + "/table-top.yaml"
                               : args.scenario;
  scenarios::ScenarioSpec spec = scenarios::load_scenario_spec(file);
  const Orbit orbit = orbit_of(spec.world.scene);
  scenarios::Rehearsal rehearsal(spec);
  live_frame(rehearsal, orbit, true);  // warm-up: GL buffers, JPEG tables

  auto time_frames = [&](auto free_camera) {
    const auto start = Clock::now();
    for (int i = 0; i < args.frames; ++i) live_frame(rehearsal, orbit, free_camera(i));
    return 1000 * seconds_since(start) / args.frames;
  };
  const double eyes_ms = time_frames([](int) { return false; });
  const double all_ms = time_frames([](int) { return true; });
  const double frame_ms = time_frames([](int i) { return i % kFreeCameraEvery == 0; });

  const double simulated = 2.0;
  const auto start = Clock::now();
  rehearsal.idle(simulated);
  const double physics_share = seconds_since(start) / simulated;

  const double live_share = args.live_fps * frame_ms / 1000;
  double load[1] = {0.0};
  getloadavg(load, 1);
  nlohmann::json result{{"live_frame_ms", frame_ms},
                        {"live_fps", args.live_fps},
                        {"live_view_share", live_share},
                        {"physics_share", physics_share},
                        {"frames", args.frames},
                        {"load_average", load[0]},
                        {"scenario", file}};
  std::cout << "live frame at 320x240, JPEG: both eyes " << eyes_ms << " ms, with the free camera "
            << all_ms << " ms; the free camera every " << kFreeCameraEvery
            << " frames: " << frame_ms << " ms a frame; at " << args.live_fps
            << " frames/s the live view takes " << 100 * live_share
            << "% of the real-time budget, the physics " << 100 * physics_share
            << "% (load average " << load[0] << ")\n";
  if (!args.json.empty()) write_file_atomically(args.json, result.dump(2) + "\n");
}

void register_bench_rehearse_command(CLI::App& app) {
  auto args = std::make_shared<BenchRehearseArguments>();
  auto* command = bench_command(app).add_subcommand(
      "rehearse",
      "What the rehearsal's live view costs the twin's real-time budget: the time of one live\n"
      "frame (both eyes and the free camera at 320x240, JPEG-encoded) times the live view's\n"
      "frames per second, beside the physics' own share.");
  command
      ->add_option("--scenario", args->scenario,
                   "Table-top scenario whose world to rehearse (default: the shipped table-top)")
      ->check(input_file());
  command->add_option("--frames", args->frames, "Live frames timed")->capture_default_str();
  command->add_option("--live-fps", args->live_fps, "Live-view frames per second")
      ->capture_default_str();
  command->add_option("--json", args->json, "Write the figures as JSON to this file")
      ->check(output_file());
  command->callback([args] { run_bench_rehearse(*args); });
}

const CommandRegistration registration{"bench rehearse", register_bench_rehearse_command};

}  // namespace
}  // namespace icub::cli
