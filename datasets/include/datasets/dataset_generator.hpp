// The synthetic iCubWorld generator behind `icub-twin generate`: the sequence
// plan of each preset, and the run that turns the plan into a dataset on disk with sharding,
// worker threads, resume, a progress report, the assembled manifest and DIR/summary.json.
//
// The plan (plan_dataset) is a canonical list of sequences; each one is one exploration session
// (sim/exploration/exploration_session.hpp) of one object, one mode, one set and one acquisition
// day, with a seed derived from the dataset seed and the sequence id (so a sequence's frames do not
// depend on the shard, the job count or which other sequences exist):
//  - hello-icubworld (iCubWorld 1.0): the 7 "icubworld1" catalogue objects × {human, robot} ×
//    {train (day 1), test (day 2: another day's look, new trajectories)} × 500 frames, 320×240;
//  - categorization: the 10 "categorization" categories; train = instances 1–3, human mode,
//    day 1; test sets demonstrator (instances 1–3, new sessions, day 2), categorization (the
//    new instance 4, day 2), robot (instances 1–3, robot mode, day 2), background (instances
//    1–3, day 3 with stronger background and clutter changes); 200 frames each, 640×480, crops
//    160×160 (scaled with the width); `sets` chooses some of the five;
//  - transformations (iCubWorld Transformations): the "icwt" catalogue objects (`categories`,
//    default all 20, × `instances`, default 10) × each object's own pair of days (one of
//    {1,2}, {3,4}, {5,6}, {7,8}, from the seed) × {ROT2D, ROT3D, SCALE, TRANSL, MIX}, human mode
//    following make_transformation_trajectory and tracked by depth, left and right eye, 200
//    frames at 10 frames/s (MIX twice as many), 640×480, written as the released tree
//    (dataset_layout.hpp) with a running frame counter and absolute time stamps per object-day.
// The days of a preset share one AcquisitionDay per index (seed from the dataset seed and the
// day), so all sequences of a day have the same look, as in iCubWorld.
//
// The run (generate_dataset) locks DIR (dataset_lock.hpp), checks or writes DIR/generator.json
// (every input that shapes the bytes: a dataset never mixes two), takes the sequences of one
// shard, skips the complete ones on --resume once their record and files check out
// (sequence_record.hpp; a partial or damaged one is redone from scratch by SequenceWriter), hands
// the rest to `jobs` workers (threads that create their sessions, hence their GL contexts,
// through the factory; or, with worker_command, processes), then assembles DIR/manifest.jsonl over
// the *whole* plan (complete sequences only, canonical order) and writes DIR/summary.json from it.
// Shards may run into the same DIR, one after the other or at the same time (one writer per shard:
// the lock refuses a second run of a shard, and a whole-plan run beside a shard); the last one to
// finish writes the full manifest (or run `--resume` without a shard afterwards: it skips
// everything and assembles).
//
//   GeneratorOptions options;  options.preset = DatasetPreset::hello_icubworld;
//   options.out = "out";  options.frames = 10;  options.jobs = 2;
//   const DatasetPlan plan = plan_dataset(options);                 // what --dry-run prints
//   GeneratorResult result = generate_dataset(options, exploration_session_factory());
//   std::printf("%.1f frames/s\n", result.summary.frames_per_s);
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/frame_stage_timer.hpp"
#include "common/progress_reporter.hpp"
#include "datasets/dataset_layout.hpp"
#include "datasets/dataset_writer.hpp"
#include "sim/control/trajectory.hpp"
#include "sim/exploration/exploration_session.hpp"

namespace icub {
template <typename Options>
class OptionTable;
}  // namespace icub

namespace icub::datasets {

struct PlannedSequence;

struct GeneratorOptions {
  DatasetPreset preset = DatasetPreset::hello_icubworld;
  std::filesystem::path out;  // dataset root (created unless dry_run)
  std::uint64_t seed = 1;     // dataset seed: every sequence and day seed derives from it
  int frames = 0;  // frames per sequence; 0 → the preset's (500 / 200 / 200; MIX twice that)
  int width = 0, height = 0;    // eye image size; 0 → the preset's (320×240 / 640×480)
  ShardSpec shard;              // this run's part of the plan
  int jobs = 1;                 // workers, each with its own sessions and GL context
  bool resume = false;          // skip complete sequences (partial and damaged ones are redone)
  bool verify = false;          // with resume: check the checksum of every file, not only its size
  std::filesystem::path scene;  // the scene file the factory loads ("" → the lab, lab_scene_path)
  // A directory of PNG/JPEG photos hung as the lab's posters (sim/lab/lab_photos.hpp; "" → the
  // scene's procedural posters). check() lists and loads every photo first.
  std::filesystem::path backgrounds;
  // A folder of user objects (sim/objects/user_objects.hpp) added to the catalogue; with it,
  // hello-icubworld's `categories` may name user categories to show their objects instead.
  std::filesystem::path objects;
  // Transformations only: comma-separated iCWT categories ("" → all 20, in release order) and
  // instances per category (0 → the release's 10).
  std::string categories;
  int instances = 0;
  // Transformations and categorization: comma-separated sets ("" → all five of the preset).
  std::string sets;
  std::string cue;  // human mode's tracking cue: "motion" | "depth" | "" (transformations: depth)
  bool masks = false, depth = false;  // also write each frame's object mask / depth image
  // PNG compression, JPEG quality. PNG: the fastest lossless setting (kPngFastest,
  // docs/tuning.md#png-setting).
  ImageWriteOptions images{.png_compression = kPngFastest};
  // Benchmarks (`icub-twin bench generate`): generate only the shard's sequences for which this
  // returns true (empty: all); the others count as missing in the assembled manifest.
  std::function<bool(const PlannedSequence&)> select;
  bool record_stage_times = false;  // fill GeneratorSummary::stage_times (frame_stage_timer.hpp)
  // With jobs > 1: run each worker as this command (argv; the first is the executable), a
  // process that calls serve_generator_worker (generator_worker.hpp) and makes its sessions
  // with exploration_session_factory(scene), instead of as a thread calling the factory given
  // to generate_dataset. Each process has its own GL: the twin's renders in two threads of one
  // process share llvmpipe's screen, which is slower and not safe (docs/reliability.md).
  std::vector<std::string> worker_command;
  // One-line notices of the run ("resume: sequence <id> is damaged (...); generating it again"),
  // told as they happen; the CLI prints them on stderr.
  std::function<void(const std::string& line)> notice;
  // Throws icub::usage_error naming the field ("frames", "width", "jobs", "out", ...).
  void check() const;
  // preset, out, seed, frames, width, height, shard, jobs, resume, verify.
  static const OptionTable<GeneratorOptions>& table();
};

// One sequence of the plan: what to produce and where (sequence_paths(out, key)).
struct PlannedSequence {
  std::size_t position = 0;  // index in the canonical plan (what --shard splits)
  SequenceKey key;
  std::string object;  // catalogue name of the object shown
  int frames = 0;
  std::uint64_t seed = 0;   // the session's seed, also the manifest's "seed"
  sim::AcquisitionDay day;  // day.index == key.day
  std::optional<sim::Transformation> transformation;  // transformations preset only
  sim::SessionOutputs outputs;                        // size, crop side, frame rate, right eye
  sim::TrackingCue cue = sim::TrackingCue::motion;    // human mode
  double start_time = 0.0;  // transformations: epoch seconds of the first frame's image
  bool write_masks = false, write_depth = false;  // GeneratorOptions::masks / depth
};

struct DatasetPlan {
  DatasetPreset preset = DatasetPreset::hello_icubworld;
  std::vector<PlannedSequence> sequences;  // the whole plan, canonical order
  std::vector<std::size_t> shard;          // positions this shard owns
  std::uint64_t shard_frames() const;
  std::uint64_t total_frames() const;
  std::vector<SequenceKey> keys() const;  // of the whole plan
};

// The plan of options.preset (options.check() first). Deterministic: same options, same plan.
DatasetPlan plan_dataset(const GeneratorOptions& options);

// Rough bytes on disk for the shard's sequences (frames, crops, manifest lines), from measured
// average encoded sizes of the twin's frames (see dataset_generator_plan.cpp).
std::uint64_t estimate_disk_bytes(const DatasetPlan& plan);

// The seed of a named thing (a sequence id, "day2") under a dataset seed: a 64-bit hash that is
// the same on every machine.
std::uint64_t derived_seed(std::uint64_t dataset_seed, std::string_view name);

// Creates the session that produces one sequence's frames (called on the worker thread).
using SessionFactory =
    std::function<std::unique_ptr<sim::ExplorationSession>(const PlannedSequence& sequence)>;
// The real twin: make_human_session / make_robot_session with the sequence's options
// (dataset_generator_sessions.cpp), in `scene_path` or, if empty, the lab (sim::lab_scene_path),
// every preset's default.
SessionFactory exploration_session_factory(const std::string& scene_path = "");

// Quality figures of a dataset, computed from its manifest.
struct DatasetQuality {
  std::uint64_t frames = 0;
  std::uint64_t human_frames_visible = 0;  // human-mode frames with a true box
  std::uint64_t human_iou_ge_0_5 = 0;
  std::uint64_t robot_frames_centre_in_image = 0;  // robot-mode frames whose object centre
  std::uint64_t robot_box_contains_centre = 0;     // projects inside the image
  std::vector<std::uint64_t> human_iou_histogram = std::vector<std::uint64_t>(10, 0);  // [0,.1)…
  // The released tree (transformations): frames its left eye wrote, those of them whose box has
  // IoU ≥ 0.5 with the true box, and the frames left out by reason ("no blob", ...).
  std::uint64_t released_left_frames = 0, released_left_iou_ge_0_5 = 0;
  std::map<std::string, std::uint64_t> not_written{};
  std::optional<double> human_iou_ge_0_5_fraction() const;           // none without such frames
  std::optional<double> robot_box_contains_centre_fraction() const;  // idem
  std::optional<double> released_iou_ge_0_5_fraction() const;        // idem
  void add(const ManifestRecord& record, int image_width, int image_height);
};
// Streams a manifest file (memory does not grow with it).
DatasetQuality dataset_quality(const std::filesystem::path& manifest, int image_width,
                               int image_height);
// The detection release's lists (transformations): ImageSets/train.txt and test.txt, the ids
// ("mug/mug1/ROT2D/day5/left/00005481") of the left frames written on each object's first and
// second day, streamed from the manifest.
void write_image_sets(const std::filesystem::path& root, const std::filesystem::path& manifest);
// The IoU distribution as a few lines of text ("[0.0, 0.1)  12  ####").
std::string format_iou_histogram(const DatasetQuality& quality);

struct GeneratorSummary {
  std::uint64_t frames = 0;            // in the assembled manifest (complete sequences)
  std::uint64_t frames_generated = 0;  // by this run
  double frames_per_s = 0.0;           // frames_generated / wall time of the generation
  // CPU seconds of the whole process (every thread, llvmpipe's included) and of the worker
  // processes while generating: on a shared machine frames_generated / cpu_s is the less
  // load-dependent speed figure.
  double cpu_s = 0.0;
  std::size_t sequences_complete = 0, sequences_skipped = 0, sequences_generated = 0;
  std::vector<std::string> sequences_missing;  // of the whole plan (other shards, failures)
  std::vector<std::string> sequences_damaged;  // complete on disk but damaged: redone (--resume)
  // With GeneratorOptions::record_stage_times: the workers' time per stage, summed over them.
  FrameStageTimes stage_times;
  double worker_peak_rss_mb = 0.0;  // worker processes: the sum of their peak resident sizes
  DatasetQuality quality;
};

struct GeneratorResult {
  GeneratorSummary summary;
  std::filesystem::path manifest, summary_json;
};

// Progress in frames of this shard (resumed sequences count as skipped).
using GeneratorProgress = ProgressReporter::Callback;

// Generates the shard's sequences and writes DIR/manifest.jsonl and DIR/summary.json:
//   {"frames", "frames_per_s", "human_iou_ge_0_5_fraction", "robot_box_contains_centre_fraction",
//    ...details: frames_generated, cpu_s, frames_per_cpu_s, sequences, human_iou_histogram}
// (a fraction is null when the dataset has no frame it applies to). The first error of any job
// stops the others at their next frame and is rethrown (icub::Error naming the file and reason);
// sequences cut short stay partial, to be redone by --resume. A DIR whose generator.json records
// another input (preset, seed, frames, resolution, scene, image settings, format) is a usage
// error naming the first one that differs; keys an older generator.json lacks are not compared.
GeneratorResult generate_dataset(const GeneratorOptions& options, const SessionFactory& factory,
                                 const GeneratorProgress& progress = {});

// The end of a run into `root`: assembles root/manifest.jsonl over the whole plan from the
// complete sequences' records, computes the quality figures from it and writes root/summary.json
// (generate_dataset's last step; `dataset merge` ends with it too).
GeneratorResult finish_dataset(const std::filesystem::path& root, const DatasetPlan& plan,
                               GeneratorSummary summary);

// The summary.json text of a summary (what generate_dataset writes).
std::string summary_json(const GeneratorSummary& summary);

}  // namespace icub::datasets
