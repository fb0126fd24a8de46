// `icub-twin bench generate`: end-to-end speed of the dataset generator (docs/benchmarks.md) —
// the real datasets::generate_dataset with the twin's sessions, for a few sequences of each preset
// and mode, a short fixed number of frames each, into a temporary directory (removed after).
// Per run (preset × mode) it reports:
//   frames_per_s            frames / wall seconds of the whole run (session set-up included);
//   steady_frames_per_s     frames per wall second once the sessions are set up
//                           (jobs × frames / the workers' wall seconds outside set-up);
//   projected_frames_per_s  the same run with the preset's full sequence length (set-up per
//                           sequence + that many frames at the steady per-frame time);
//   frames_per_cpu_s, cpu_ms_per_frame   process CPU (all threads, llvmpipe's included, and
//                           the worker processes of --jobs N);
//   peak_rss_mb             the process's peak resident size during the run (VmHWM, reset
//                           before each run through /proc/self/clear_refs), plus each worker
//                           process's peak;
//   stages_ms_per_frame     wall ms per frame of each stage (common/frame_stage_timer.hpp), summed
//                           over the workers: setup, simulate, render, capture, detect, crop,
//                           encode_write, commit, other;
//   load_average            1-minute load average at the start and the end of the run.
// JSON (--json FILE): {"machine": {"cpus", "load_average"}, "runs": [{"preset", "mode",
//   "jobs", "sequences", "frames_per_sequence", "frames", "resolution": [w, h], ...the figures
//   above...}]}.
//
//   icub-twin bench generate --preset hello-icubworld --mode human --jobs 2 --frames 100
#include <spdlog/spdlog.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli/command_registry.hpp"
#include "cli/option_flags.hpp"
#include "cli/path_checks.hpp"
#include "cli/twin/generator_worker_command.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"

namespace icub::cli {
namespace {
namespace fs = std::filesystem;

struct BenchGenerateArguments {
  std::string preset = "all";
  std::string mode = "all";
  int frames = 60;    // per sequence
  int sequences = 4;  // per preset and mode; 0: every sequence of the mode
  int jobs = 2;
  std::uint64_t seed = 1;
  int png_compression = datasets::GeneratorOptions{}.images.png_compression;
  std::string scene;
  std::string json;
  std::string keep;  // keep the datasets under this directory instead of a temporary one
};

double load_average() {
  double load[1] = {0.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

// Resets the process's peak resident size (Linux ≥ 4.0); false where it cannot.
bool reset_peak_rss() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  return bool(clear.flush());
}

// VmHWM of /proc/self/status in MB (peak resident size since start or the last reset).
double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  return -1.0;
}

std::vector<sim::ExplorationMode> modes_of(datasets::DatasetPreset preset) {
  if (preset == datasets::DatasetPreset::transformations) return {sim::ExplorationMode::human};
  return {sim::ExplorationMode::human, sim::ExplorationMode::robot};
}

// `count` positions of the plan's sequences of `mode`, spread evenly over them (0: all).
std::set<std::size_t> pick_sequences(const datasets::DatasetPlan& plan, sim::ExplorationMode mode,
                                     int count) {
  std::vector<std::size_t> of_mode;
  for (const datasets::PlannedSequence& s : plan.sequences)
    if (s.key.mode == mode) of_mode.push_back(s.position);
  std::set<std::size_t> picked;
  const std::size_t n = count <= 0 ? of_mode.size() : std::min(of_mode.size(), std::size_t(count));
  for (std::size_t i = 0; i < n; ++i) picked.insert(of_mode[i * of_mode.size() / n]);
  return picked;
}

fs::path make_run_directory(const BenchGenerateArguments& args, const std::string& name) {
  if (!args.keep.empty()) {
    const fs::path dir = fs::path(args.keep) / name;
    fs::remove_all(dir);
    return dir;
  }
  std::string pattern = (fs::temp_directory_path() / "icub-bench-generate-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw Error("cannot create a temporary directory").file(pattern);
  return fs::path(pattern) / name;
}

nlohmann::json run_one(const BenchGenerateArguments& args, datasets::DatasetPreset preset,
                       sim::ExplorationMode mode) {
  datasets::GeneratorOptions options;
  options.preset = preset;
  options.seed = args.seed;
  options.frames = args.frames;
  options.jobs = args.jobs;
  options.images.png_compression = args.png_compression;
  options.record_stage_times = true;
  if (options.jobs > 1) options.worker_command = generator_worker_command();
  const std::string name = std::string(datasets::preset_name(preset)) + "-" + to_string(mode);
  options.out = name;  // the plan does not depend on where it goes
  const datasets::DatasetPlan plan = datasets::plan_dataset(options);
  const std::set<std::size_t> picked = pick_sequences(plan, mode, args.sequences);
  if (picked.empty())
    throw usage_error("preset " + name + " has no sequences of this mode", "--mode");
  options.out = make_run_directory(args, name);
  options.select = [&picked](const datasets::PlannedSequence& s) {
    return picked.count(s.position) > 0;
  };
  const datasets::PlannedSequence& first = plan.sequences[*picked.begin()];
  const int preset_frames = [&] {
    datasets::GeneratorOptions defaults = options;
    defaults.frames = 0;
    return datasets::plan_dataset(defaults).sequences.front().frames;
  }();

  const double load_start = load_average();
  const bool rss_reset = reset_peak_rss();
  datasets::GeneratorResult result;
  try {
    result = datasets::generate_dataset(options, datasets::exploration_session_factory(args.scene));
  } catch (...) {
    if (args.keep.empty()) fs::remove_all(options.out.parent_path());
    throw;
  }
  const double rss = peak_rss_mb() + result.summary.worker_peak_rss_mb;
  const double load_end = load_average();
  if (args.keep.empty()) fs::remove_all(options.out.parent_path());

  const datasets::GeneratorSummary& s = result.summary;
  const double frames = double(s.frames_generated);
  const int jobs = std::min<int>(args.jobs, int(picked.size()));
  const icub::FrameStageTimes& t = s.stage_times;
  double working_s = 0.0;  // the workers' wall seconds outside set-up
  nlohmann::json stages = nlohmann::json::object(), stages_cpu = nlohmann::json::object();
  for (int i = 0; i < icub::kFrameStageCount; ++i) {
    const auto stage = static_cast<icub::FrameStage>(i);
    stages[std::string(icub::frame_stage_name(stage))] = 1e3 * t.wall_s[i] / frames;
    stages_cpu[std::string(icub::frame_stage_name(stage))] = 1e3 * t.thread_cpu_s[i] / frames;
    if (stage != icub::FrameStage::setup) working_s += t.wall_s[i];
  }
  const double setup_per_sequence = t.wall(icub::FrameStage::setup) / double(picked.size());
  const double frame_s = working_s / frames;  // one worker's wall seconds per frame
  nlohmann::json run;
  run["preset"] = std::string(datasets::preset_name(preset));
  run["mode"] = to_string(mode);
  run["jobs"] = jobs;
  run["sequences"] = picked.size();
  run["frames_per_sequence"] = args.frames;
  run["frames"] = s.frames_generated;
  run["resolution"] = {first.outputs.width, first.outputs.height};
  run["right_eye"] = first.outputs.right_eye;
  run["png_compression"] = args.png_compression;
  run["wall_s"] = frames / s.frames_per_s;
  run["frames_per_s"] = s.frames_per_s;
  run["steady_frames_per_s"] = jobs / frame_s;
  run["projected_frames_per_s"] =
      jobs * preset_frames / (setup_per_sequence + preset_frames * frame_s);
  run["preset_frames_per_sequence"] = preset_frames;
  run["setup_s_per_sequence"] = setup_per_sequence;
  run["cpu_s"] = s.cpu_s;
  run["frames_per_cpu_s"] = s.cpu_s > 0.0 ? frames / s.cpu_s : 0.0;
  run["cpu_ms_per_frame"] = 1e3 * s.cpu_s / frames;
  run["peak_rss_mb"] = rss;
  run["peak_rss_reset"] = rss_reset;
  run["stages_ms_per_frame"] = stages;
  run["stages_thread_cpu_ms_per_frame"] = stages_cpu;
  run["load_average"] = {load_start, load_end};
  return run;
}

void print_run(const nlohmann::json& run) {
  std::printf(
      "%-16s %-5s %d job(s) %zu x %d frames %dx%d: %.1f frames/s (steady %.1f, projected at %d "
      "frames %.1f), %.1f frames per CPU s (%.1f ms), peak RSS %.0f MB, load %.1f -> %.1f\n",
      run["preset"].get<std::string>().c_str(), run["mode"].get<std::string>().c_str(),
      run["jobs"].get<int>(), run["sequences"].get<std::size_t>(),
      run["frames_per_sequence"].get<int>(), run["resolution"][0].get<int>(),
      run["resolution"][1].get<int>(), run["frames_per_s"].get<double>(),
      run["steady_frames_per_s"].get<double>(), run["preset_frames_per_sequence"].get<int>(),
      run["projected_frames_per_s"].get<double>(), run["frames_per_cpu_s"].get<double>(),
      run["cpu_ms_per_frame"].get<double>(), run["peak_rss_mb"].get<double>(),
      run["load_average"][0].get<double>(), run["load_average"][1].get<double>());
  for (const char* key : {"stages_ms_per_frame", "stages_thread_cpu_ms_per_frame"}) {
    std::printf(std::string(key) == "stages_ms_per_frame" ? "  ms per frame, wall:      "
                                                          : "  ms per frame, thread CPU:");
    for (const auto& [stage, ms] : run[key].items())
      std::printf(" %s %.2f", stage.c_str(), ms.get<double>());
    std::printf("\n");
  }
  std::fflush(stdout);
}

void run_bench_generate(const BenchGenerateArguments& args) {
  if (args.frames < 1 || args.frames > 10000)
    throw usage_error("must lie in [1, 10000]", "--frames");
  if (args.sequences < 0) throw usage_error("must be >= 0 (0: all)", "--sequences");
  if (args.jobs < 1 || args.jobs > 64) throw usage_error("must lie in [1, 64]", "--jobs");
  if ((args.png_compression < 0 || args.png_compression > 9) &&
      args.png_compression != icub::kPngFastest)
    throw usage_error("must be -1 (fastest) or in [0, 9]", "--png-compression");
  if (args.mode != "all" && args.mode != "human" && args.mode != "robot")
    throw usage_error("expected human, robot or all, got '" + args.mode + "'", "--mode");
  std::vector<datasets::DatasetPreset> presets;
  if (args.preset == "all")
    presets = {datasets::DatasetPreset::hello_icubworld, datasets::DatasetPreset::categorization,
               datasets::DatasetPreset::transformations};
  else
    presets = {datasets::parse_preset(args.preset)};

  nlohmann::json result;
  result["machine"]["cpus"] = std::thread::hardware_concurrency();
  result["machine"]["load_average"] = load_average();
  result["runs"] = nlohmann::json::array();
  for (datasets::DatasetPreset preset : presets) {
    for (sim::ExplorationMode mode : modes_of(preset)) {
      if (args.mode != "all" && args.mode != to_string(mode)) continue;
      nlohmann::json run = run_one(args, preset, mode);
      print_run(run);
      result["runs"].push_back(std::move(run));
    }
  }
  if (result["runs"].empty())
    throw usage_error("preset " + args.preset + " has no " + args.mode + "-mode sequences",
                      "--mode");
  if (!args.json.empty()) icub::write_file_atomically(args.json, result.dump(2) + "\n");
}

void register_bench_generate_command(CLI::App& app) {
  auto args = std::make_shared<BenchGenerateArguments>();
  auto* command = bench_command(app).add_subcommand(
      "generate",
      "End-to-end speed of `icub-twin generate` (simulate, render, detect, crop, encode, write)\n"
      "per preset and mode: frames/s (wall and per CPU second), peak RSS and the time per stage,\n"
      "on a few short sequences written to a temporary directory.");
  command
      ->add_option("--preset", args->preset,
                   "hello-icubworld, categorization, transformations or all")
      ->capture_default_str();
  command->add_option("--mode", args->mode, "human, robot or all")->capture_default_str();
  command->add_option("--frames", args->frames, "Frames per sequence")->capture_default_str();
  command
      ->add_option("--sequences", args->sequences,
                   "Sequences per preset and mode, spread over the plan (0: all)")
      ->capture_default_str();
  command->add_option("--jobs", args->jobs, "Worker processes (as generate --jobs)")
      ->capture_default_str();
  command->add_option("--seed", args->seed, "Dataset seed")->capture_default_str();
  command->add_option("--png-compression", args->png_compression, "PNG compression level 0-9")
      ->capture_default_str();
  command
      ->add_option(
          "--scene", args->scene,
          "Scene file (default: the lab, models/scenes/lab.yaml; the plain room without furniture: "
          "models/scenes/tabletop.yaml)")
      ->check(input_file());
  command->add_option("--json", args->json, "Write the figures as JSON to this file")
      ->check(output_file());
  command
      ->add_option("--keep", args->keep,
                   "Write the datasets under this directory and keep them (default: a "
                   "temporary directory, removed)")
      ->check(output_directory());
  // The generator's fields that this command sets from its flags.
  const std::vector<FlagAlias> flags{
      {"preset", "--preset"}, {"frames", "--frames"}, {"jobs", "--jobs"}, {"seed", "--seed"}};
  command->callback([args, flags] { naming_flags(flags, [&] { run_bench_generate(*args); }); });
}

const CommandRegistration registration{"bench generate", register_bench_generate_command};

}  // namespace
}  // namespace icub::cli
