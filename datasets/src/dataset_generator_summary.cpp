// The generator's quality figures (human-mode detector IoU, robot-mode FK box
// containing the object's centre), computed by streaming a manifest, and summary.json.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"

namespace icub::datasets {

std::optional<double> DatasetQuality::human_iou_ge_0_5_fraction() const {
  if (human_frames_visible == 0) return std::nullopt;
  return double(human_iou_ge_0_5) / double(human_frames_visible);
}

std::optional<double> DatasetQuality::robot_box_contains_centre_fraction() const {
  if (robot_frames_centre_in_image == 0) return std::nullopt;
  return double(robot_box_contains_centre) / double(robot_frames_centre_in_image);
}

std::optional<double> DatasetQuality::released_iou_ge_0_5_fraction() const {
  if (released_left_frames == 0) return std::nullopt;
  return double(released_left_iou_ge_0_5) / double(released_left_frames);
}

void DatasetQuality::add(const ManifestRecord& r, int image_width, int image_height) {
  ++frames;
  if (!r.not_written.empty()) ++not_written[r.not_written];
  if (!r.right_image.empty() || !r.not_written.empty()) {  // a released-tree frame
    if (!r.image.empty()) {
      ++released_left_frames;
      if (r.iou >= 0.5) ++released_left_iou_ge_0_5;
    }
  }
  if (r.mode == sim::ExplorationMode::human && r.box_true) {
    // "Frames where the object is visible": it has a true box. No detection counts as IoU 0.
    ++human_frames_visible;
    const double value = r.box_detected ? r.iou : 0.0;
    if (value >= 0.5) ++human_iou_ge_0_5;
    const auto bins = human_iou_histogram.size();
    human_iou_histogram[std::min(bins - 1, std::size_t(std::max(0.0, value) * double(bins)))]++;
  } else if (r.mode == sim::ExplorationMode::robot && r.object_centre_px) {
    const cv::Point2d c = *r.object_centre_px;
    if (c.x < 0 || c.y < 0 || c.x >= image_width || c.y >= image_height) return;
    ++robot_frames_centre_in_image;
    if (r.box_detected && r.box_detected->contains(c)) ++robot_box_contains_centre;
  }
}

DatasetQuality dataset_quality(const std::filesystem::path& manifest, int image_width,
                               int image_height) {
  std::ifstream in(manifest);
  if (!in) throw Error("cannot open the manifest").file(manifest.string());
  DatasetQuality quality;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      quality.add(parse_manifest_line(line), image_width, image_height);
    } catch (Error& e) {
      e.file(manifest.string()).line(number);
      throw;
    }
  }
  return quality;
}

void write_image_sets(const std::filesystem::path& root, const std::filesystem::path& manifest) {
  std::ifstream in(manifest);
  if (!in) throw Error("cannot open the manifest").file(manifest.string());
  std::error_code error;
  std::filesystem::create_directories(root / "ImageSets", error);
  if (error) throw Error("cannot create: " + error.message()).file((root / "ImageSets").string());
  AtomicFileWriter train(root / "ImageSets" / "train.txt"), test(root / "ImageSets" / "test.txt");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    ManifestRecord r;
    try {
      r = parse_manifest_line(line);
    } catch (Error& e) {
      e.file(manifest.string()).line(number);
      throw;
    }
    // "part3/mug/mug1/ROT2D/day5/left/00005481.jpg" → "mug/mug1/ROT2D/day5/left/00005481"
    const std::size_t slash = r.image.find('/'), dot = r.image.rfind('.');
    if (r.image.empty() || !r.image.starts_with("part") || slash == std::string::npos ||
        dot == std::string::npos || dot < slash)
      continue;
    (r.split == "train" ? train : test).write(r.image.substr(slash + 1, dot - slash - 1) + "\n");
  }
  train.commit();
  test.commit();
}

std::string format_iou_histogram(const DatasetQuality& q) {
  if (q.human_frames_visible == 0)
    return "human-mode IoU: no human frame with the object visible\n";
  std::string text = "human-mode detector IoU over " + std::to_string(q.human_frames_visible) +
                     " frames with the object visible:\n";
  const std::size_t bins = q.human_iou_histogram.size();
  std::uint64_t peak = 1;
  for (std::uint64_t c : q.human_iou_histogram) peak = std::max(peak, c);
  for (std::size_t i = 0; i < bins; ++i) {
    const std::uint64_t c = q.human_iou_histogram[i];
    char row[96];
    std::snprintf(row, sizeof row, "  [%.1f, %.1f%c %7llu %5.1f%%  ", double(i) / double(bins),
                  double(i + 1) / double(bins), i + 1 == bins ? ']' : ')', (unsigned long long)c,
                  100.0 * double(c) / double(q.human_frames_visible));
    text +=
        row + std::string(std::size_t(std::lround(40.0 * double(c) / double(peak))), '#') + "\n";
  }
  return text;
}

std::string summary_json(const GeneratorSummary& s) {
  using nlohmann::json;
  const auto optional_number = [](const std::optional<double>& v) {
    return v ? json(*v) : json(nullptr);
  };
  json j = json::object();
  j["frames"] = s.frames;
  j["frames_per_s"] = s.frames_per_s;
  j["human_iou_ge_0_5_fraction"] = optional_number(s.quality.human_iou_ge_0_5_fraction());
  j["robot_box_contains_centre_fraction"] =
      optional_number(s.quality.robot_box_contains_centre_fraction());
  j["frames_generated"] = s.frames_generated;
  j["cpu_s"] = s.cpu_s;
  j["frames_per_cpu_s"] = s.cpu_s > 0.0 ? double(s.frames_generated) / s.cpu_s : 0.0;
  j["sequences"] = {{"complete", s.sequences_complete},
                    {"generated", s.sequences_generated},
                    {"skipped", s.sequences_skipped},
                    {"missing", s.sequences_missing}};
  json edges = json::array();
  const std::size_t bins = s.quality.human_iou_histogram.size();
  for (std::size_t i = 0; i <= bins; ++i) edges.push_back(double(i) / double(bins));
  j["human_iou_histogram"] = {{"edges", edges},
                              {"counts", s.quality.human_iou_histogram},
                              {"frames_visible", s.quality.human_frames_visible}};
  j["robot_frames_centre_in_image"] = s.quality.robot_frames_centre_in_image;
  if (s.quality.released_left_frames > 0 || !s.quality.not_written.empty()) {
    j["released"] = {
        {"left_frames", s.quality.released_left_frames},
        {"iou_ge_0_5_fraction", optional_number(s.quality.released_iou_ge_0_5_fraction())},
        {"not_written", s.quality.not_written}};
  }
  return j.dump(2) + "\n";
}

}  // namespace icub::datasets
