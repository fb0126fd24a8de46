// The generator's run (dataset_generator.hpp): resume checks, workers (threads, or processes
// with generator_worker_processes.cpp) that each turn sessions into sequences through
// SequenceWriter, then the assembled manifest and summary.json.
#include "datasets/dataset_generator.hpp"

#include <chrono>
#include <ctime>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "common/error.hpp"
#include "common/fnv1a.hpp"
#include "datasets/dataset_identity.hpp"
#include "datasets/dataset_lock.hpp"
#include "datasets/sequence_record.hpp"
#include "generator_work.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::datasets {
namespace fs = std::filesystem;
namespace {

// Returns whether DIR was generated before generator.json had a "format" (and the sequence
// records their file lists).
bool check_or_write_identity(const GeneratorOptions& options, const DatasetPlan& plan) {
  const nlohmann::json wanted = dataset_identity(options, plan);
  const std::optional<nlohmann::json> existing = read_dataset_identity(options.out);
  if (!existing) {
    write_file_atomically(options.out / "generator.json", wanted.dump(2) + "\n");
    return false;
  }
  if (const auto difference = identity_difference(*existing, wanted)) {
    const std::string what =
        "the dataset in " + options.out.string() + " was generated with " + *difference;
    if (options.resume)
      throw usage_error(what + "; resume with the same inputs or use another output directory",
                        "resume");
    throw usage_error(what + "; use another output directory or delete it", "out");
  }
  return identity_predates_file_lists(*existing);
}

double process_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

int count_pixels_equal(const cv::Mat& segmentation, int id) {
  if (segmentation.empty() || segmentation.type() != CV_32S) return 0;
  return cv::countNonZero(segmentation == id);
}

// The released tree's clock and eyes (transformations): each eye's image stamp is the frame's
// time after the sequence's start with a few milliseconds of jitter, the blob message's stamp a
// tracker latency before the left image's, and each eye drops a frame now and then, on its own
// (docs/datasets.md#the-released-tree-from-the-twin).
class ReleaseClock {
 public:
  static constexpr double kJitterS = 0.004, kMinLatencyS = 0.004, kMaxLatencyS = 0.030;
  static constexpr double kDropProbability = 0.02;
  explicit ReleaseClock(std::uint64_t seed) : state_(seed) {}
  void stamp(FrameOutput& out, const PlannedSequence& sequence) {
    const double t = sequence.start_time + out.record.t;
    out.image_time = t + kJitterS * (2.0 * unit() - 1.0);
    out.right_image_time = t + kJitterS * (2.0 * unit() - 1.0);
    out.box_time = out.image_time - (kMinLatencyS + (kMaxLatencyS - kMinLatencyS) * unit());
    out.write_left = unit() >= kDropProbability;
    out.write_right = unit() >= kDropProbability;
  }

 private:
  std::uint64_t state_;
  double unit() {  // [0, 1) from splitmix64: the same numbers on every machine
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return double((z ^ (z >> 31)) >> 11) * 0x1p-53;
  }
};

FrameOutput frame_output(sim::Frame frame, int index, const PlannedSequence& sequence,
                         int object_id) {
  if (frame.rgb.empty())
    throw Error("the session returned frame " + std::to_string(index) + " without an image")
        .field("Frame.rgb");
  if (sequence.outputs.right_eye && frame.right_rgb.empty())
    throw Error("the session returned frame " + std::to_string(index) + " without a right eye")
        .field("Frame.right_rgb");
  FrameOutput out;
  out.index = index;
  out.frame = std::move(frame.rgb);
  out.right_frame = std::move(frame.right_rgb);
  out.crop = std::move(frame.crop);
  // The depth cue reports its blob; otherwise the object's visible pixels stand in for it.
  out.blob_pixels = !frame.box_detected   ? 0
                    : frame.blob_centroid ? frame.blob_pixels
                                          : count_pixels_equal(frame.segmentation, object_id);
  // Robot mode: the real module tracks the hand, not a blob (-1 pixels), and writes the square
  // around it that it crops.
  if (sequence.key.mode == sim::ExplorationMode::robot && frame.box_detected) {
    out.blob_pixels = -1;
    out.img_info_box = frame.crop_window;
  }
  if (sequence.write_masks && !frame.segmentation.empty())
    out.mask = frame.segmentation == object_id;
  if (sequence.write_depth) out.depth = frame.depth;
  out.centroid = frame.blob_centroid;
  out.right_centroid = frame.right_blob_centroid;
  out.right_box = frame.right_box_detected;
  ManifestRecord& r = out.record;
  r.t = frame.t;
  r.box_detected = frame.box_detected;
  r.box_true = frame.box_true;
  r.visible_fraction = frame.visible_fraction;
  r.joints = std::move(frame.joints);
  const Eigen::Vector3d p = frame.world_from_camera.translation();
  const Eigen::Quaterniond q(frame.world_from_camera.rotation());
  r.camera_pose = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
  r.seed = sequence.seed;
  if (sequence.write_masks || sequence.write_depth) {
    std::array<double, 9> K{};
    for (int i = 0; i < 9; ++i) K[std::size_t(i)] = frame.K(i / 3, i % 3);
    r.K = K;
    const Eigen::Vector3d t = frame.world_from_object.translation();
    const Eigen::Quaterniond o(frame.world_from_object.rotation());
    r.object_pose = std::array<double, 7>{t.x(), t.y(), t.z(), o.w(), o.x(), o.y(), o.z()};
  }
  // A centre left of or above the image is not recorded.
  if (frame.object_centre_px && frame.object_centre_px->x >= 0.0 &&
      frame.object_centre_px->y >= 0.0)
    r.object_centre_px = frame.object_centre_px;
  return out;
}

// Produces one sequence; returns false if told to stop meanwhile (left partial).
bool produce_sequence(const GeneratorOptions& options, const PlannedSequence& sequence,
                      const SessionFactory& factory, const SequenceControl& control) {
  const int object_id = sim::ObjectCatalogue::builtin().get(sequence.object).id;
  std::optional<FrameStageScope> setup_stage(std::in_place, FrameStage::setup);
  std::unique_ptr<sim::ExplorationSession> session = factory(sequence);
  if (!session) throw Error("the session factory returned no session for " + sequence.key.id());
  SequenceWriter writer(options.out, sequence.key, options.images);
  ReleaseClock clock(sequence.seed ^ 0xc10c4ull);
  setup_stage.reset();
  for (int i = 0; i < sequence.frames; ++i) {
    if (control.stopped()) return false;
    if (session->done())
      throw Error("the session of " + sequence.key.id() + " ended after " + std::to_string(i) +
                  " of " + std::to_string(sequence.frames) + " frames");
    std::optional<FrameStageScope> simulate_stage(std::in_place, FrameStage::simulate);
    sim::Frame frame = session->next_frame();  // simulate, render, capture, detect, crop
    simulate_stage.reset();
    FrameOutput output = frame_output(std::move(frame), i, sequence, object_id);
    if (writer.paths().released_tree()) clock.stamp(output, sequence);
    {
      const FrameStageScope write_stage(FrameStage::encode_write);
      writer.write_frame(std::move(output));
    }
    control.frame_written();
  }
  const FrameStageScope commit_stage(FrameStage::commit);
  writer.commit();
  return true;
}

void worker(const GeneratorOptions& options, const SessionFactory& factory, WorkQueue& queue,
            ProgressReporter& progress) {
  std::optional<FrameStageRecording> recording;
  if (options.record_stage_times) recording.emplace();
  // Adds this worker's stage times to the run's, however the worker ends.
  struct AddStageTimes {
    std::optional<FrameStageRecording>& recording;
    WorkQueue& queue;
    ~AddStageTimes() {
      if (recording) queue.add_stage_times(recording->finish());
    }
  } add_stage_times{recording, queue};
  const SequenceControl control{[&] { return queue.stopped(); },
                                [&] {
                                  queue.count_frame();
                                  progress.advance();
                                }};
  try {
    while (const PlannedSequence* sequence = queue.next())
      if (generate_sequence(options, *sequence, factory, control)) queue.count_generated();
  } catch (...) {
    queue.fail(std::current_exception());
  }
}

}  // namespace

bool generate_sequence(const GeneratorOptions& options, const PlannedSequence& sequence,
                       const SessionFactory& factory, const SequenceControl& control) {
  const std::string where = "sequence " + sequence.key.id() + " (" + sequence.object + "): ";
  try {
    return produce_sequence(options, sequence, factory, control);
  } catch (const Error& e) {  // the same error, told which sequence it happened in
    Error error(where + e.message(), e.kind());
    if (e.file()) error.file(*e.file());
    if (e.line()) error.line(*e.line());
    if (e.field()) error.field(*e.field());
    throw error;
  } catch (const std::exception& e) {
    throw Error(where + e.what());
  }
}

GeneratorResult generate_dataset(const GeneratorOptions& options, const SessionFactory& factory,
                                 const GeneratorProgress& progress_callback) {
  const DatasetPlan plan = plan_dataset(options);  // checks the options
  std::error_code error;
  fs::create_directories(options.out, error);
  if (error || !fs::is_directory(options.out))
    throw Error("cannot create the output directory: " +
                (error ? error.message() : std::string("not a directory")))
        .file(options.out.string())
        .field("out");
  const DatasetLock lock(options.out, options.shard);  // held until this returns or throws
  // Every run (fresh or resumed) may reuse the directory of the same dataset (its other
  // shards, a killed run), never one generated with other options.
  const OlderRecords older_records =
      check_or_write_identity(options, plan) ? OlderRecords::accepted : OlderRecords::damaged;

  GeneratorSummary summary;
  std::vector<const PlannedSequence*> todo;
  std::uint64_t skipped_frames = 0;
  for (std::size_t p : plan.shard) {
    const PlannedSequence& s = plan.sequences[p];
    if (options.select && !options.select(s)) continue;
    if (options.resume && sequence_state(options.out, s.key) == SequenceState::complete) {
      const std::optional<std::string> damage =
          sequence_damage(options.out, s.key, s.frames,
                          options.verify ? FileCheck::checksum : FileCheck::size, older_records);
      if (!damage) {
        ++summary.sequences_skipped;
        skipped_frames += std::uint64_t(s.frames);
        continue;
      }
      summary.sequences_damaged.push_back(s.key.id());
      if (options.notice)
        options.notice("resume: sequence " + s.key.id() + " is damaged (" + *damage +
                       "); generating it again");
    }
    todo.push_back(&s);
  }

  std::uint64_t shard_frames = skipped_frames;
  for (const PlannedSequence* s : todo) shard_frames += std::uint64_t(s->frames);
  ProgressReporter progress(shard_frames, progress_callback);
  if (skipped_frames > 0) progress.skip(skipped_frames);
  WorkQueue queue(std::move(todo));
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  const int jobs = int(std::min<std::size_t>(std::size_t(options.jobs), queue.size()));
  if (jobs <= 1) {
    worker(options, factory, queue, progress);
  } else {
    // Worker processes when a command is given: OSMesa contexts in one process share one
    // llvmpipe screen (docs/reliability.md#osmesa-in-two-threads).
    const bool processes = !options.worker_command.empty();
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j)
      threads.emplace_back([&] {
        if (processes)
          run_worker_process(options, queue, progress);
        else
          worker(options, factory, queue, progress);
      });
    for (std::thread& t : threads) t.join();
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = process_cpu_seconds() - cpu_start + queue.worker_cpu_s();
  queue.rethrow_if_failed();
  progress.finish();

  summary.sequences_generated = queue.generated();
  summary.frames_generated = queue.frames();
  summary.frames_per_s = elapsed > 0.0 ? double(summary.frames_generated) / elapsed : 0.0;
  summary.cpu_s = cpu;
  summary.stage_times = queue.stage_times();
  summary.worker_peak_rss_mb = queue.worker_peak_rss_mb();

  return finish_dataset(options.out, plan, std::move(summary));
}

GeneratorResult finish_dataset(const fs::path& root, const DatasetPlan& plan,
                               GeneratorSummary summary) {
  GeneratorResult result;
  result.manifest = root / "manifest.jsonl";
  result.summary_json = root / "summary.json";
  const AssembledManifest assembled = assemble_manifest(root, plan.keys(), result.manifest);
  summary.frames = assembled.lines;
  summary.sequences_complete = assembled.sequences;
  summary.sequences_missing = assembled.missing;
  const sim::SessionOutputs& outputs = plan.sequences.front().outputs;
  summary.quality = dataset_quality(result.manifest, outputs.width, outputs.height);
  if (plan.preset == DatasetPreset::transformations) write_image_sets(root, result.manifest);
  write_file_atomically(result.summary_json, summary_json(summary));
  result.summary = std::move(summary);
  return result;
}

}  // namespace icub::datasets
