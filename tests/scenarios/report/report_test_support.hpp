// A small synthetic ScenarioResult for the report tests: three labels, 40 frames with boxes, a
// timeline of commands and answers, confusion, reaction times, stability samples, two pictures
// and a short video stream; and a fresh temporary directory per test.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "scenarios/scenario_report.hpp"

namespace icub::testing {

inline scenarios::ScenarioResult make_result() {
  using namespace icub::scenarios;
  ScenarioResult r;
  r.name = "on-the-fly-human";
  r.scenario_file = "scenarios/on-the-fly-human.yaml";
  r.mode = "human";
  r.seed = 42;
  r.realtime = false;
  r.scenario = {{"name", r.name}, {"mode", "human"}, {"script", {"train mug", "what"}}};
  r.versions = {{"icub_twin", "0.1.0"}, {"mujoco", "2.2.2"}, {"opencv", "4.6.0"}};
  r.metrics = {{"voted_accuracy", 0.875},
               {"frame_accuracy", 0.71},
               {"reaction_time_s", 1.25},
               {"label_flicker_per_s", 0.4},
               {"latency_features_ms", 2.1},
               {"frames", 40},
               {"detection_iou", 0.6180339887498949}};
  r.criteria = {{"voted_accuracy", ">=", 0.8, "fraction", std::nullopt, false},
                {"reaction_time_s", "<=", 1.0, "s", std::nullopt, false},
                {"detection_iou", ">", 0.5, "", std::nullopt, false}};
  evaluate_criteria(r);  // accuracy and IoU pass, reaction time fails
  r.labels = {"mug", "ball", "can"};
  r.confusion = {{9, 1, 0}, {0, 8, 2}, {1, 0, 9}};
  r.reaction_times_s = {0.8, 1.1, 1.25, 0.95, 2.0, 1.4};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-5, 5);
  for (int i = 0; i < 40; ++i) {
    FrameRecord f;
    f.t = 0.05 * i;
    f.truth = r.labels[static_cast<std::size_t>(i / 14)];
    f.predicted = i % 5 == 0 ? "ball" : f.truth;
    f.voted = i < 6 ? "" : f.truth;
    f.box = perception::ImageBox{100 + jitter(random), 80 + jitter(random), 80, 80};
    f.iou = 0.6;
    r.frames.push_back(f);
    r.stability.push_back({f.t, 0.01 + 0.001 * (i % 7), 0.7 + 0.005 * (i % 5), 0.9});
  }
  r.timeline = {{0.0, "command", "train mug"},
                {0.7, "learn", "mug: 14 examples"},
                {0.7, "command", "train ball"},
                {1.4, "command", "what"},
                {1.65, "answer", "what → can (expected can)"},
                {1.9, "note", "done"}};
  for (int i = 0; i < 2; ++i) {
    cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(90, 120, 150));
    cv::circle(frame, {140, 120}, 30, cv::Scalar(20, 200, 240), cv::FILLED);
    r.pictures.push_back(annotated_picture(frame, r.frames[static_cast<std::size_t>(10 + 20 * i)],
                                           "frame " + std::to_string(10 + 20 * i)));
  }
  for (int i = 0; i < 12; ++i) {
    cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(40, 40, 40));
    cv::rectangle(frame, cv::Rect(5 + 8 * i, 30, 30, 30), cv::Scalar(0, 255, 0), cv::FILLED);
    r.video_frames.push_back(frame);
  }
  r.video_fps = 10;
  return r;
}

// A fresh, empty directory under the system temporary directory, removed by the destructor.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "icub-report-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ignored);
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Every regular file under `directory` (recursively), as paths relative to it.
inline std::vector<std::string> files_under(const std::filesystem::path& directory) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(directory))
    if (entry.is_regular_file())
      files.push_back(std::filesystem::relative(entry.path(), directory).string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace icub::testing
