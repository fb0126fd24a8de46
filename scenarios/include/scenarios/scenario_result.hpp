// ScenarioResult — everything one run of a scenario produced, as a value: the scenario runner
// (scenarios/scenario_runner.hpp) fills it; the reports (scenarios/scenario_report.hpp:
// report.json, report.md with pictures, JUnit XML, baseline comparison, video) only read it.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "perception/image_box.hpp"

namespace icub::scenarios {

// A pass/fail criterion of a scenario file, and how it turned out.
struct CriterionResult {
  std::string metric;            // a key of ScenarioResult::metrics, e.g. "voted_accuracy"
  std::string op;                // ">=", ">", "<=", "<", "==", "!="
  double value = 0;              // the threshold from the scenario file
  std::string units;             // e.g. "s", "fraction" (free text, for reports)
  std::optional<double> actual;  // none: the metric was not produced (→ failure)
  bool success = false;
};

// One time-stamped event of the run (simulated seconds since the start).
struct TimelineEvent {
  double t = 0;
  std::string kind;  // "command" | "answer" | "action" | "learn" | "note"
  std::string text;  // e.g. "train mug", "what → mug (expected mug)", "push mug: success"
};

// One processed eye frame, kept for pictures and per-frame metrics.
struct FrameRecord {
  double t = 0;
  std::string truth;                        // the object shown ("" if none)
  std::string predicted;                    // frame-level answer ("" if no box / not asked)
  std::string voted;                        // answer voted over the buffer, "" while not stable
  std::optional<perception::ImageBox> box;  // the box the crop came from
  double iou = 0;                           // with the true box (0 without one)
};

// An annotated picture for the report (frame with box and label drawn on it).
struct ReportPicture {
  std::string caption;
  cv::Mat image;  // BGR
};

struct ScenarioResult {
  std::string name;  // scenario name from the file
  std::string scenario_file;
  std::string mode;  // "human" | "robot" | "table-top" | "stability"
  std::uint64_t seed = 0;
  bool realtime = false;
  nlohmann::json scenario;                      // the parsed scenario, echoed into report.json
  std::map<std::string, std::string> versions;  // "icub_twin", "mujoco", "opencv", ...
  std::map<std::string, double> metrics;        // flat metric name → value
  std::vector<CriterionResult> criteria;
  std::vector<TimelineEvent> timeline;
  std::vector<FrameRecord> frames;
  std::vector<std::string> labels;          // class labels, confusion order
  std::vector<std::vector<int>> confusion;  // [truth][predicted], voted answers
  std::vector<double> reaction_times_s;     // one per answered request
  // Shift-stability over consecutive frames: time, code MSD, support overlap, cosine.
  struct StabilitySample {
    double t = 0, msd = 0, support_overlap = 0, cosine = 0;
  };
  std::vector<StabilitySample> stability;
  std::map<std::string, double> stage_latency_ms;  // mean per frame: features, coding, ...
  std::vector<ReportPicture> pictures;
  std::vector<cv::Mat> video_frames;  // eye stream with overlays, only when a video is asked
  double video_fps = 20;

  bool success() const;  // every criterion succeeded (and there is at least one)
};

}  // namespace icub::scenarios
