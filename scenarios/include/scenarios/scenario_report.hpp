// Scenario reports — pure functions of a ScenarioResult (scenarios/scenario_result.hpp) that judge
// it and write it out, for `icub-twin run`:
//  - criteria: evaluate_criterion() compares one metric with its threshold (a metric the run did
//    not produce, or a NaN, is a failure that names the metric); ScenarioResult::success();
//  - write_report(result, DIR): DIR/report.json (the contract below), DIR/report.md (Markdown),
//    DIR/report.html (the same for browsers) and the pictures they show, under DIR/pictures/:
//    annotated frames, confusion matrix, reaction-time histogram, stability plot, timeline of
//    commands and answers;
//  - write_video(result, FILE.mp4): the eye stream with overlays (ScenarioResult::video_frames),
//    H.264 through the ffmpeg binary (raw BGR frames piped to its stdin);
//  - baselines for CI: write_baseline() stores a run's metrics with per-metric tolerances and the
//    direction that counts as a regression; find_regressions() compares a run with one;
//  - write_junit(result, FILE.xml): one JUnit <testcase> per criterion, as CARLA's scenario runner.
//
// Every file is written atomically (common/atomic_file.hpp): a temporary beside it, renamed into
// place. Everything is rendered in memory before the first file is written; a directory that
// cannot be created or written is an icub::Error naming the path, and the files this call already
// wrote are removed again, so a failed call leaves no half-written report.
//
// report.json:
//   {"name", "scenario_file", "scenario": {...parsed file...}, "mode", "seed", "realtime",
//    "success", "versions": {...},
//    "criteria": [{"metric": m, "op": o, "value": v, "units": u, "actual": a|null,
//                  "status": "success"|"failure"}],
//    "metrics": {name: value|null (NaN/inf)}, "stage_latency_ms": {...},
//    "labels": [...], "confusion": [[...]], "reaction_times_s": [...],
//    "stability": [{"t", "msd", "support_overlap", "cosine"}],
//    "timeline": [{"t", "kind", "text"}],
//    "frames": [{"t", "truth", "predicted", "voted", "box": [x, y, w, h]|null, "iou"}],
//    "pictures": [{"file": "pictures/....png", "caption"}]}
//
// Baseline file (JSON, hand-editable):
//   {"format": "icub-twin-baseline/1", "scenario": "on-the-fly-human", "seed": 1,
//    "realtime": false,
//    "metrics": {"voted_accuracy": {"value": 0.92, "tolerance": 0.05, "regression": "lower"},
//                "reaction_time_s": {"value": 1.1, "tolerance": 0.2, "regression": "higher"},
//                "frames": {"value": 300, "tolerance": 0, "regression": "both"}}}
//   "regression": "lower" — a drop below value − tolerance is a regression (higher is better);
//   "higher" — a rise above value + tolerance is (lower is better); "both" — any change beyond
//   the tolerance is. A baseline metric the run did not produce is a regression too; run metrics
//   the baseline does not list are ignored.
//
//   evaluate_criteria(result);                          // fills actual/success from result.metrics
//   ReportFiles files = write_report(result, "out/run1");  // out/run1/report.json, report.md
//   if (video) write_video(result, "out/run1/eye.mp4");
//   write_junit(result, "out/junit.xml");
//   for (const Regression& r : find_regressions(result, read_baseline("base.json")))
//     std::cerr << r.message << "\n";                   // non-empty → exit non-zero
//   write_baseline(result, "base.json");                // store this run as the new baseline
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "scenarios/scenario_result.hpp"

namespace icub::scenarios {

// ---- criteria -------------------------------------------------------------------------------

// True for the comparison operators a criterion may use: ">=", ">", "<=", "<", "==", "!=".
bool is_criterion_op(const std::string& op);

// `actual op value`; an unknown op is icub::usage_error (field "op"). "==" and "!=" compare
// with a relative tolerance of 1e-9 (metrics are doubles printed and parsed back).
bool compare(double actual, const std::string& op, double value);

// Looks `metric` up in `metrics` and judges it. A missing metric leaves `actual` empty and is a
// failure; a NaN/infinite actual is a failure. Throws usage_error for an unknown op.
CriterionResult evaluate_criterion(const std::string& metric, const std::string& op, double value,
                                   const std::string& units,
                                   const std::map<std::string, double>& metrics);

// Re-evaluates every result.criteria entry (metric, op, value, units as given) against
// result.metrics, filling `actual` and `success`.
void evaluate_criteria(ScenarioResult& result);

// One line for logs, reports and JUnit messages, e.g.
// "voted_accuracy = 0.71 fraction, needs >= 0.8: failure" or
// "reaction_time_s: not produced by the run (needs <= 1.5 s): failure".
std::string describe(const CriterionResult& criterion);

// ---- overlays (for the runner: report pictures and video frames) ----------------------------

// Draws a record's box and labels on a BGR frame in place: the box green when the voted (else
// frame-level) answer equals the truth, red when it differs, yellow with no truth; the text
// "<predicted> | voted <voted>" above the box, "t = 1.25 s  truth <truth>" in the top-left corner.
void draw_overlay(cv::Mat& bgr, const FrameRecord& record);

// A copy of `bgr` with draw_overlay() applied, as a report picture.
ReportPicture annotated_picture(const cv::Mat& bgr, const FrameRecord& record, std::string caption);

// ---- report.json, report.md and pictures ----------------------------------------------------

// The report.json document above (pictures listed with the names write_report gives them).
nlohmann::json report_json(const ScenarioResult& result);

struct ReportFiles {
  std::filesystem::path json;                   // DIR/report.json
  std::filesystem::path markdown;               // DIR/report.md
  std::filesystem::path html;                   // DIR/report.html (the same sections, for browsers)
  std::vector<std::filesystem::path> pictures;  // DIR/pictures/*.png, in the order shown
};

// Creates DIR (and its parents) if needed and writes report.json, report.md, report.html and the
// pictures.
// Pictures without data are left out (no confusion matrix without labels, no histogram without
// reaction times, ...). Throws icub::Error naming the path when anything cannot be written.
// Written again into the same DIR, the pictures an older report had and this one does not
// (its names only: frame_NN.png, timeline.png, ...) are removed; other files are left alone.
ReportFiles write_report(const ScenarioResult& result, const std::filesystem::path& directory);

// ---- video ----------------------------------------------------------------------------------

// Encodes `frames` (BGR, 8-bit; every frame resized to the first one's size, padded to even
// dimensions) as H.264 MP4 at `fps` by piping raw frames to the `ffmpeg` binary found on PATH
// (installed by tools/setup.sh). Written to a temporary beside FILE, renamed on success. Throws
// icub::Error naming FILE when there are no frames, ffmpeg is missing, or it fails (with the last
// line of ffmpeg's stderr).
void write_video(const std::vector<cv::Mat>& frames, double fps, const std::filesystem::path& file);

// write_video(result.video_frames, result.video_fps, file).
void write_video(const ScenarioResult& result, const std::filesystem::path& file);

// The streaming form of write_video, for runs too long to keep every frame in memory (a 320×240
// frame is 230 kB): ffmpeg starts with the first add(), whose size every later frame is resized
// to; commit() finishes the file and renames it into place. Destroyed without commit(), ffmpeg
// is stopped and the temporary removed. Errors as write_video's.
//
//   VideoEncoder video("out/eye.mp4", 20);
//   for (...) { draw_overlay(frame, record); video.add(frame); }
//   video.commit();
class VideoEncoder {
 public:
  VideoEncoder(std::filesystem::path file, double fps);  // checks the arguments only
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const cv::Mat& frame);  // BGR, grey or BGRA, 8-bit
  void commit();                   // throws when no frame was added
  int frames() const { return frames_; }

 private:
  void start(cv::Size size);
  [[noreturn]] void fail(const std::string& message);
  void discard() noexcept;

  std::filesystem::path file_;
  double fps_;
  cv::Size size_;
  std::unique_ptr<AtomicFileWriter> output_;  // ffmpeg writes its temporary; commit renames it
  std::FILE* errors_ = nullptr;               // ffmpeg's stderr
  int socket_ = -1;                           // ffmpeg's stdin
  int pid_ = -1;
  int frames_ = 0;
  bool committed_ = false;
};

// ---- baselines (CI regression checks) -------------------------------------------------------

enum class RegressionDirection {
  lower,   // higher is better: a drop below value − tolerance is a regression
  higher,  // lower is better: a rise above value + tolerance is a regression
  both,    // any change beyond the tolerance is a regression
};
std::string to_string(RegressionDirection direction);  // "lower" | "higher" | "both"

struct BaselineMetric {
  double value = 0;
  double tolerance = 0;  // absolute, ≥ 0
  RegressionDirection regression = RegressionDirection::both;
};

struct Baseline {
  std::string scenario;  // the scenario name; empty matches any
  std::optional<std::uint64_t> seed;
  std::optional<bool> realtime;
  std::map<std::string, BaselineMetric> metrics;
};

// How write_baseline picks tolerances and directions.
struct BaselineOptions {
  // tolerance = max(absolute_tolerance, relative_tolerance × |value|).
  double absolute_tolerance = 0.02;
  double relative_tolerance = 0.05;
  // Compute timings (names with the word "ms", "latency", "compute", "wall" or "training_time",
  // words split at '_' and '.', e.g. "update_ms_class_2", "latency_ms.total") depend on the
  // machine and its load: left out of the baseline unless asked for, then with this relative
  // tolerance and direction "higher".
  bool include_compute_timings = false;
  double timing_relative_tolerance = 1.0;
  void check() const;  // throws icub::Error naming the bad field
};

// The direction of a metric: from the scenario's criteria when one names it (">=", ">" →
// lower; "<=", "<" → higher; "==", "!=" → both), else from its name ("accuracy", "iou",
// "success", "overlap", "cosine", "share", "count_correct" → lower; "time", "latency", "_ms",
// "_s", "msd", "flicker", "error" → higher), else both.
RegressionDirection regression_direction(const ScenarioResult& result, const std::string& metric);

Baseline make_baseline(const ScenarioResult& result, const BaselineOptions& options = {});
nlohmann::json to_json(const Baseline& baseline);
// `source` names the file in errors (file and field, e.g. "metrics.voted_accuracy.tolerance").
Baseline baseline_from_json(const nlohmann::json& json, const std::string& source);
Baseline read_baseline(const std::filesystem::path& file);
void write_baseline(const ScenarioResult& result, const std::filesystem::path& file,
                    const BaselineOptions& options = {});

struct Regression {
  std::string metric;
  std::optional<double> actual;  // none: the run did not produce the metric
  BaselineMetric baseline;
  std::string message;  // e.g. "voted_accuracy regressed: 0.81 < 0.92 − 0.05 (baseline)"
};

// Every baseline metric the run regressed on, in metric-name order; empty when the run is within
// tolerance. Throws usage_error when the baseline names another scenario.
std::vector<Regression> find_regressions(const ScenarioResult& result, const Baseline& baseline);

// ---- JUnit XML ------------------------------------------------------------------------------

// <testsuites><testsuite name=scenario tests=N failures=F> with one <testcase> per criterion
// (name "<metric> <op> <value>", classname "icub-twin.<scenario>"), a failing one carrying
// <failure message="describe(criterion)">; a scenario without criteria is one failing testcase
// "criteria". Text and attributes are XML-escaped (control characters dropped).
std::string junit_xml(const ScenarioResult& result);
void write_junit(const ScenarioResult& result, const std::filesystem::path& file);

}  // namespace icub::scenarios
