// `icub-twin generate`: the synthetic iCubWorld generator (docs/datasets.md) — the twin's human-
// and robot-mode exploration sessions written out as iCubWorld-layout datasets (frames, crops,
// img_info.txt, a JSON-lines manifest, summary.json). The work is datasets::generate_dataset
// (datasets/dataset_generator.hpp); this file parses the flags, prints the --dry-run plan, draws
// the progress bar and prints the summary.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/option_flags.hpp"
#include "cli/path_checks.hpp"
#include "cli/twin/generator_worker_command.hpp"
#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"

namespace icub::cli {
namespace {

struct GenerateArguments {
  std::string resolution;
  bool dry_run = false;
  std::string scene;
  std::shared_ptr<OptionFlags<datasets::GeneratorOptions>> flags;
};

// The generator's options that are flags ("width" and "height" come from --resolution).
const std::vector<std::string> kFields{
    "preset", "out",   "seed",  "frames", "categories", "instances",   "sets",   "cue",
    "masks",  "depth", "shard", "jobs",   "resume",     "backgrounds", "verify", "objects"};

// "WxH" → width, height (usage error on --resolution otherwise).
std::pair<int, int> parse_resolution(const std::string& text) {
  const auto bad = [&] {
    return usage_error("expected WxH in pixels, e.g. 320x240, got '" + text + "'", "--resolution");
  };
  const auto x = text.find('x');
  if (x == std::string::npos) throw bad();
  int w = 0, h = 0;
  const char* begin = text.data();
  const auto [end_w, e1] = std::from_chars(begin, begin + x, w);
  const auto [end_h, e2] = std::from_chars(begin + x + 1, begin + text.size(), h);
  if (x == 0 || e1 != std::errc() || end_w != begin + x || x + 1 == text.size() ||
      e2 != std::errc() || end_h != begin + text.size() || w <= 0 || h <= 0)
    throw bad();
  return {w, h};
}

std::string human_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 4) {
    bytes /= 1000.0;
    ++u;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", bytes, units[u]);
  return text;
}

std::string duration(double seconds) {
  if (seconds < 0) return "?";
  const long s = long(seconds + 0.5);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  return text;
}

void print_plan(const datasets::GeneratorOptions& options, const datasets::DatasetPlan& plan) {
  const datasets::PlannedSequence& first = plan.sequences.front();
  std::printf("plan: %s, seed %llu, %zu sequences of %d frames at %dx%d; this shard (%d/%d): %zu\n",
              std::string(datasets::preset_name(plan.preset)).c_str(),
              (unsigned long long)options.seed, plan.sequences.size(), first.frames,
              first.outputs.width, first.outputs.height, options.shard.index, options.shard.count,
              plan.shard.size());
  std::printf("%5s  %-36s %-10s %-5s %3s %6s  %s\n", "#", "sequence", "object", "mode", "day",
              "frames", "seed");
  for (std::size_t p : plan.shard) {
    const datasets::PlannedSequence& s = plan.sequences[p];
    std::printf("%5zu  %-36s %-10s %-5s %3d %6d  %llu\n", p, s.key.id().c_str(), s.object.c_str(),
                to_string(s.key.mode).c_str(), s.key.day, s.frames, (unsigned long long)s.seed);
  }
  std::printf("total: %llu frames in %zu sequences, about %s on disk (estimate); nothing written\n",
              (unsigned long long)plan.shard_frames(), plan.shard.size(),
              human_bytes(double(datasets::estimate_disk_bytes(plan))).c_str());
}

// A progress bar on stderr: redrawn in place on a terminal, a line every 10 s otherwise.
datasets::GeneratorProgress progress_bar() {
  if (spdlog::get_level() > spdlog::level::info) return {};
  const bool terminal = ::isatty(2) != 0;
  auto last_line = std::make_shared<double>(-1e9);
  return [terminal, last_line](const icub::ProgressReport& r) {
    // Off a terminal: a line every 10 s and the final one (not the last frame's twice).
    if (!terminal && !r.finished && (r.elapsed_s - *last_line < 10.0 || r.done == r.total)) return;
    *last_line = r.elapsed_s;
    const double fraction = r.total > 0 ? double(r.done) / double(r.total) : 1.0;
    const int width = 30, filled = int(fraction * width + 0.5);
    std::fprintf(stderr, "%s[%s%s] %llu/%llu frames  %.1f frames/s  ETA %s%s", terminal ? "\r" : "",
                 std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(width - filled), '.').c_str(), (unsigned long long)r.done,
                 (unsigned long long)r.total, r.rate_per_s,
                 duration(r.finished ? 0.0 : r.eta_s).c_str(), terminal && !r.finished ? "" : "\n");
    std::fflush(stderr);
  };
}

void print_summary(const datasets::GeneratorResult& result) {
  const datasets::GeneratorSummary& s = result.summary;
  const auto fraction = [](const std::optional<double>& v) {
    char text[32];
    if (!v) return std::string("n/a");
    std::snprintf(text, sizeof text, "%.3f", *v);
    return std::string(text);
  };
  std::printf(
      "generated %llu frames (%zu sequences, %zu already complete) at %.1f frames/s "
      "(%.1f per CPU second)\n",
      (unsigned long long)s.frames_generated, s.sequences_generated, s.sequences_skipped,
      s.frames_per_s, s.cpu_s > 0.0 ? double(s.frames_generated) / s.cpu_s : 0.0);
  std::printf("dataset: %llu frames in %zu complete sequences\n", (unsigned long long)s.frames,
              s.sequences_complete);
  std::printf("human mode: detector IoU >= 0.5 on %s of the frames with the object visible\n",
              fraction(s.quality.human_iou_ge_0_5_fraction()).c_str());
  std::printf("robot mode: FK box contains the object's centre on %s of the frames\n",
              fraction(s.quality.robot_box_contains_centre_fraction()).c_str());
  std::printf("%s", datasets::format_iou_histogram(s.quality).c_str());
  if (s.quality.released_left_frames > 0 || !s.quality.not_written.empty()) {
    std::printf("released tree: %llu left frames written, box IoU >= 0.5 on %s of them\n",
                (unsigned long long)s.quality.released_left_frames,
                fraction(s.quality.released_iou_ge_0_5_fraction()).c_str());
    for (const auto& [reason, count] : s.quality.not_written)
      std::printf("  not written (%s): %llu frames\n", reason.c_str(), (unsigned long long)count);
  }
  std::printf("manifest: %s\nsummary:  %s\n", result.manifest.c_str(), result.summary_json.c_str());
  if (!s.sequences_missing.empty())
    spdlog::warn(
        "{} sequences of the plan are not complete yet (other shards?); the manifest lists "
        "the complete ones only — run again with --resume to finish them",
        s.sequences_missing.size());
}

void run_generate(const GenerateArguments& args) {
  datasets::GeneratorOptions options;
  args.flags->apply(options);
  options.scene = args.scene;
  if (options.jobs > 1) options.worker_command = generator_worker_command();
  options.notice = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  if (!args.resolution.empty())
    std::tie(options.width, options.height) = parse_resolution(args.resolution);
  datasets::DatasetPlan plan;
  args.flags->checked([&] { plan = datasets::plan_dataset(options); });  // checks every option
  if (!options.shard.origin.empty())
    spdlog::info("shard {}/{} from the {}", options.shard.index, options.shard.count,
                 options.shard.origin);
  if (args.dry_run) {
    print_plan(options, plan);
    return;
  }
  spdlog::info("generating {} frames ({} sequences) into {} with {} job(s)", plan.shard_frames(),
               plan.shard.size(), options.out.string(), options.jobs);
  datasets::GeneratorResult result;
  args.flags->checked([&] {
    result = datasets::generate_dataset(options, datasets::exploration_session_factory(args.scene),
                                        progress_bar());
  });
  print_summary(result);
}

constexpr const char* kFooter = R"(
Presets (the layouts of the released iCubWorld sets):
  hello-icubworld  iCubWorld 1.0: 7 objects x {human, robot} x {train (day 1), test (day 2,
                   new trajectories)} x 500 frames, 320x240, crops 80x80 (human) / 160x160 (robot)
                     DIR/frames/<mode>/<split>/<object>/NNNNN.png
                     DIR/crops/<mode>/<split>/<object>/NNNNN.png
  categorization   10 categories x 3 training instances x 200 frames (human, day 1); test sets
                   demonstrator (same instances), categorization (new instance), robot,
                   background; 640x480, crops 160x160; --sets train,categorization generates
                   only those two (the sequences are the same as in the whole preset)
                     DIR/frames/<set>/<category>/<instance>/NNNNN.png
                     DIR/crops/<set>/<category>/<instance>_NNNNN.png
  transformations  iCubWorld Transformations, as released: the 20 iCWT categories (--categories
                   mug,book or --categories 5 selects) x 10 instances (--instances N) x {ROT2D,
                   ROT3D, SCALE, TRANSL, MIX} (--sets) x each object's own pair of days; 200
                   frames at ~10 frames/s (MIX 400), left and right eye, 640x480, tracked by
                   depth (--cue depth):
                     DIR/part<K>/<category>/<category><N>/<set>/day<D>/{left,right}/<8 digits>.jpg
                       with img_info.txt in each eye folder and img_info_LR.txt per day folder
                     DIR/part<K>_cropped/... (256x256 crops), DIR/Annotations/... (VOC XML),
                     DIR/Images/... (the left frames), DIR/ImageSets/{train,test}.txt
                     DIR/crops/<set>/day<D>/<category>/<category><N>_NNNNN.png (the twin's)
                   A frame is written only when the tracker has a blob, and each eye drops a
                   few frames on its own, as the real acquisition; the manifest keeps every
                   frame with the reason ("not_written"). `icub-twin dataset check DIR` checks
                   the tree against the released format.
Every frame folder has an img_info.txt (name img_t bb_t cx cy blobPixels tlx tly w h); every
crop root (DIR/crops/<mode>/<split>, DIR/crops/<set>, DIR/crops/<set>/day<N>) is an image folder
for `icub-twin evaluate --train ... --test ...`. DIR/manifest.jsonl has one JSON line per frame
(boxes, IoU, visible fraction, joints, camera pose, seed); DIR/summary.json the frame count,
frames/s and the quality figures; DIR/generator.json what the dataset was made with.
Human mode tracks the object by motion (the paper's acquisitions) or by depth (--cue depth: the
closest blob of the two eyes' disparity map; no table in front of the demonstrator).

Robustness: files appear atomically; a sequence is complete once DIR/sequences/<id>.jsonl
exists (its record: the manifest lines, then every file it wrote with its size and checksum).
After a crash or Ctrl-C, run the same command with --resume: complete sequences are kept once
their record parses and every file has its recorded size (--verify: and its checksum, which
reads the whole dataset); partial and damaged ones are redone, each damaged one said on stderr.
DIR/generator.json records the inputs that shape the bytes (preset, seed, frames, resolution,
scene and its hash, image settings): another value is refused, naming it. One run per shard
writes DIR (a lock in DIR; a second run of the same shard, or a whole-plan run beside a shard, is
refused, naming the first one's pid); different shards may share DIR.
`icub-twin dataset verify DIR` checks a dataset's sizes and checksums without generating.
Shards split the sequences (position p goes to shard p mod N); run them on several machines or
one after the other, into one shared DIR (then run once more with --resume, no --shard, to
assemble the manifest) or each into its own DIR (then `icub-twin dataset merge OUT DIR...`).
`--shard auto` takes I and N from a Slurm array task (sbatch --array=0-<N-1>), `--shard auto/N`
from a Kubernetes Indexed Job (JOB_COMPLETION_INDEX); tools/cluster/ has ready job files.

Examples:
  icub-twin generate --preset hello-icubworld --out hello --dry-run
  icub-twin generate --preset hello-icubworld --out hello --frames 50 --jobs 2
  icub-twin generate --preset categorization --out cat --shard 0/4 --resume
  icub-twin generate --preset transformations --out icwt --categories mug,book --instances 2
  icub-twin generate --preset hello-icubworld --out mine --objects my_objects --categories cup
  icub-twin dataset check icwt
  icub-twin evaluate --train hello/crops/human/train --test hello/crops/human/test
)";

void register_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArguments>();
  auto* command = app.add_subcommand(
      "generate",
      "Generate a synthetic iCubWorld dataset with the twin (human- and robot-mode "
      "exploration): frames, crops, img_info.txt, a JSON-lines manifest and a quality summary.");
  command->footer(kFooter);
  args->flags = std::make_shared<OptionFlags<datasets::GeneratorOptions>>(
      *command, datasets::GeneratorOptions::table(), datasets::GeneratorOptions{},
      std::vector<FlagAlias>{}, kFields);
  args->flags->option("preset")->required();
  args->flags->option("out")->required()->check(output_directory());
  args->flags->add_rename("width", "--resolution");
  args->flags->add_rename("height", "--resolution");
  command->add_option("--resolution", args->resolution,
                      "Eye image size WxH (default 320x240, 640x480 for categorization and "
                      "transformations); crops scale with the width");
  command->add_flag("--dry-run", args->dry_run,
                    "Print the plan (sequences, frames, disk estimate) and write nothing");
  command
      ->add_option(
          "--scene", args->scene,
          "Scene file (default: the lab, models/scenes/lab.yaml; the plain room without furniture: "
          "models/scenes/tabletop.yaml)")
      ->check(input_file());
  command->callback([args] { run_generate(*args); });
}

const CommandRegistration registration{"generate", register_generate_command};

}  // namespace
}  // namespace icub::cli
