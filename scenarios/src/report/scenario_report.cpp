// report.json, report.md and the report pictures (scenarios/scenario_report.hpp).
#include "scenarios/scenario_report.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <numeric>
#include <sstream>
#include <system_error>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "recognition/evaluation.hpp"
#include "report/report_format.hpp"
#include "report/report_html.hpp"
#include "scenarios/report_plots.hpp"

namespace icub::scenarios {
namespace fs = std::filesystem;
namespace {

using detail::format_number;

// One picture of the report: its file under DIR, its caption, and how to put it there. Rendering
// happens when the plan is made (before any file is written); `write` only encodes and renames.
struct PlannedPicture {
  std::string file;  // relative to DIR, e.g. "pictures/timeline.png"
  std::string caption;
  std::function<void(const fs::path&)> write;
};

std::function<void(const fs::path&)> image_writer(cv::Mat image) {
  return [image = std::move(image)](const fs::path& path) {
    icub::write_image_atomically(path, image);
  };
}

void check_confusion(const ScenarioResult& result) {
  if (result.confusion.size() != result.labels.size())
    throw Error("confusion has " + std::to_string(result.confusion.size()) + " rows for " +
                std::to_string(result.labels.size()) + " labels")
        .field("ScenarioResult.confusion");
  for (const auto& row : result.confusion)
    if (row.size() != result.labels.size())
      throw Error("a confusion row has " + std::to_string(row.size()) + " columns for " +
                  std::to_string(result.labels.size()) + " labels")
          .field("ScenarioResult.confusion");
}

// The pictures shown, in order; `render` false only names them (for report.json).
std::vector<PlannedPicture> plan_pictures(const ScenarioResult& result, bool render) {
  std::vector<PlannedPicture> plan;
  const auto add = [&](std::string file, std::string caption, auto&& draw) {
    plan.push_back({"pictures/" + std::move(file), std::move(caption), {}});
    if (render) plan.back().write = draw();
  };
  if (!result.frames.empty() || !result.timeline.empty())
    add("timeline.png", "Timeline: true object and voted answer per frame, commands and answers",
        [&] { return image_writer(draw_timeline(result)); });
  for (std::size_t i = 0; i < result.pictures.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%02zu.png", i + 1);
    const ReportPicture& picture = result.pictures[i];
    add(name, picture.caption, [&] {
      if (picture.image.empty())
        throw Error("report picture " + std::to_string(i + 1) + " ('" + picture.caption +
                    "') has no image")
            .field("ScenarioResult.pictures");
      return image_writer(picture.image);
    });
  }
  if (!result.labels.empty()) {
    add("confusion.png", "Confusion matrix of the voted answers (rows: truth, columns: answer)",
        [&] {
          check_confusion(result);
          recognition::Evaluation evaluation;
          evaluation.class_names = result.labels;
          evaluation.confusion = result.confusion;
          long total = 0, correct = 0;
          for (std::size_t r = 0; r < result.confusion.size(); ++r) {
            total += std::accumulate(result.confusion[r].begin(), result.confusion[r].end(), 0L);
            correct += result.confusion[r][r];
          }
          evaluation.accuracy = total > 0 ? static_cast<double>(correct) / total : 0.0;
          return std::function<void(const fs::path&)>([evaluation](const fs::path& path) {
            recognition::write_confusion_png(evaluation, path.string());
          });
        });
  }
  if (!result.reaction_times_s.empty())
    add("reaction_times.png", "Reaction times (request → first correct stable answer)", [&] {
      return image_writer(
          draw_histogram(result.reaction_times_s,
                         {.title = "reaction time histogram (" +
                                   std::to_string(result.reaction_times_s.size()) + " requests)",
                          .x_label = "simulated seconds"}));
    });
  if (!result.stability.empty())
    add("stability.png", "Shift-stability between consecutive frames", [&] {
      PlotSeries msd{"code MSD", {}, {}}, overlap{"support overlap", {}, {}},
          cosine{"cosine", {}, {}};
      for (const auto& s : result.stability) {
        for (PlotSeries* series : {&msd, &overlap, &cosine}) series->x.push_back(s.t);
        msd.y.push_back(s.msd);
        overlap.y.push_back(s.support_overlap);
        cosine.y.push_back(s.cosine);
      }
      cv::Mat top = draw_line_plot(
          {msd}, {.title = "code mean squared difference", .x_label = "t (simulated s)"});
      cv::Mat bottom =
          draw_line_plot({overlap, cosine}, {.title = "support overlap and cosine similarity",
                                             .x_label = "t (simulated s)",
                                             .y_min = 0.0,
                                             .y_max = 1.0});
      cv::Mat both;
      cv::vconcat(top, bottom, both);
      return image_writer(both);
    });
  return plan;
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string cell(std::string text) {  // a Markdown table cell
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string report_markdown(const ScenarioResult& result,
                            const std::vector<PlannedPicture>& pictures) {
  std::ostringstream md;
  md << "# Scenario report: " << result.name << "\n\n";
  md << "**" << (result.success() ? "SUCCESS" : "FAILURE") << "**";
  const auto failed = std::count_if(result.criteria.begin(), result.criteria.end(),
                                    [](const auto& c) { return !c.success; });
  md << " — " << result.criteria.size() - failed << " of " << result.criteria.size()
     << " criteria met\n\n";
  md << "| | |\n|---|---|\n";
  md << "| scenario file | `" << cell(result.scenario_file) << "` |\n";
  md << "| mode | " << cell(result.mode) << " |\n";
  md << "| seed | " << result.seed << " |\n";
  md << "| timing | " << (result.realtime ? "real time (slow frames dropped)" : "lockstep")
     << " |\n";
  for (const auto& [name, version] : result.versions)
    md << "| " << cell(name) << " | " << cell(version) << " |\n";
  md << "\n## Criteria\n\n";
  if (result.criteria.empty())
    md << "The scenario defines no criteria (counts as a failure).\n";
  else {
    md << "| metric | needs | actual | status |\n|---|---|---|---|\n";
    for (const CriterionResult& c : result.criteria) {
      const std::string units = c.units.empty() ? "" : " " + c.units;
      md << "| " << cell(c.metric) << " | " << cell(c.op) << " " << format_number(c.value)
         << cell(units) << " | "
         << (c.actual ? format_number(*c.actual) + cell(units) : "not produced") << " | "
         << (c.success ? "✅ success" : "❌ failure") << " |\n";
    }
  }
  md << "\n## Metrics\n\n| metric | value |\n|---|---|\n";
  for (const auto& [name, value] : result.metrics)
    md << "| " << cell(name) << " | " << format_number(value) << " |\n";
  if (!result.stage_latency_ms.empty()) {
    md << "\n## Compute latency per frame\n\n| stage | ms |\n|---|---|\n";
    for (const auto& [stage, ms] : result.stage_latency_ms)
      md << "| " << cell(stage) << " | " << format_number(ms) << " |\n";
  }
  if (!result.reaction_times_s.empty()) {
    std::vector<double> sorted = result.reaction_times_s;
    std::sort(sorted.begin(), sorted.end());
    md << "\n## Reaction times\n\n"
       << sorted.size() << " requests; median " << format_number(sorted[sorted.size() / 2])
       << " s, max " << format_number(sorted.back()) << " s.\n";
  }
  if (!pictures.empty()) {
    md << "\n## Pictures\n\n";
    for (const PlannedPicture& p : pictures)
      md << "**" << cell(p.caption) << "**\n\n![" << cell(p.caption) << "](" << p.file << ")\n\n";
  }
  if (!result.timeline.empty()) {
    constexpr std::size_t kMaxRows = 300;
    md << "\n## Timeline\n\n| t (s) | kind | event |\n|---|---|---|\n";
    for (std::size_t i = 0; i < result.timeline.size() && i < kMaxRows; ++i) {
      const TimelineEvent& e = result.timeline[i];
      char t[32];
      std::snprintf(t, sizeof(t), "%.2f", e.t);
      md << "| " << t << " | " << cell(e.kind) << " | " << cell(e.text) << " |\n";
    }
    if (result.timeline.size() > kMaxRows)
      md << "\n(" << result.timeline.size() - kMaxRows
         << " more events in report.json's \"timeline\".)\n";
  }
  return md.str();
}

nlohmann::json report_json(const ScenarioResult& result,
                           const std::vector<PlannedPicture>& pictures) {
  nlohmann::json j;
  j["name"] = result.name;
  j["scenario_file"] = result.scenario_file;
  j["scenario"] = result.scenario;
  j["mode"] = result.mode;
  j["seed"] = result.seed;
  j["realtime"] = result.realtime;
  j["success"] = result.success();
  j["versions"] = result.versions;
  j["criteria"] = nlohmann::json::array();
  for (const CriterionResult& c : result.criteria)
    j["criteria"].push_back({{"metric", c.metric},
                             {"op", c.op},
                             {"value", c.value},
                             {"units", c.units},
                             {"actual", c.actual ? number_or_null(*c.actual) : nullptr},
                             {"status", c.success ? "success" : "failure"}});
  j["metrics"] = nlohmann::json::object();
  for (const auto& [name, value] : result.metrics) j["metrics"][name] = number_or_null(value);
  j["stage_latency_ms"] = nlohmann::json::object();
  for (const auto& [name, value] : result.stage_latency_ms)
    j["stage_latency_ms"][name] = number_or_null(value);
  j["labels"] = result.labels;
  j["confusion"] = result.confusion;
  j["reaction_times_s"] = nlohmann::json::array();
  for (double t : result.reaction_times_s) j["reaction_times_s"].push_back(number_or_null(t));
  j["stability"] = nlohmann::json::array();
  for (const auto& s : result.stability)
    j["stability"].push_back({{"t", s.t},
                              {"msd", number_or_null(s.msd)},
                              {"support_overlap", number_or_null(s.support_overlap)},
                              {"cosine", number_or_null(s.cosine)}});
  j["timeline"] = nlohmann::json::array();
  for (const TimelineEvent& e : result.timeline)
    j["timeline"].push_back({{"t", e.t}, {"kind", e.kind}, {"text", e.text}});
  j["frames"] = nlohmann::json::array();
  for (const FrameRecord& f : result.frames) {
    nlohmann::json box = nullptr;
    if (f.box) box = {f.box->x, f.box->y, f.box->width, f.box->height};
    j["frames"].push_back({{"t", f.t},
                           {"truth", f.truth},
                           {"predicted", f.predicted},
                           {"voted", f.voted},
                           {"box", box},
                           {"iou", number_or_null(f.iou)}});
  }
  j["pictures"] = nlohmann::json::array();
  for (const PlannedPicture& p : pictures)
    j["pictures"].push_back({{"file", p.file}, {"caption", p.caption}});
  return j;
}

// Creates `directory` and its missing parents; returns the ones it created (deepest last), so a
// failed report can remove exactly those again.
std::vector<fs::path> create_directories_tracked(const fs::path& directory) {
  std::vector<fs::path> missing;
  for (fs::path p = directory; !p.empty(); p = p.parent_path()) {
    std::error_code error;
    if (fs::exists(p, error)) {
      if (!fs::is_directory(p, error))
        throw Error("cannot create the report directory: " + p.string() + " is not a directory")
            .file(directory.string());
      break;
    }
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  std::reverse(missing.begin(), missing.end());
  std::vector<fs::path> created;
  for (const fs::path& p : missing) {
    std::error_code error;
    if (!fs::create_directory(p, error) && error) {
      for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, error);
      throw Error("cannot create the report directory: " + error.message()).file(p.string());
    }
    created.push_back(p);
  }
  return created;
}

// A report written again into the same DIR would otherwise keep an older run's extra frames
// (frame_09.png from a run with more pictures) next to this run's: pictures this writer names
// and this report does not show are removed, nothing else.
void remove_stale_pictures(const fs::path& pictures, const std::vector<fs::path>& kept) {
  std::error_code error;
  if (!fs::is_directory(pictures, error)) return;
  static const std::vector<std::string> kFixed = {"timeline.png", "confusion.png",
                                                  "reaction_times.png", "stability.png"};
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(pictures, error)) {
    if (!entry.is_regular_file(error)) continue;
    const std::string name = entry.path().filename().string();
    const bool ours =
        std::find(kFixed.begin(), kFixed.end(), name) != kFixed.end() ||
        (name.size() == 12 && name.compare(0, 6, "frame_") == 0 &&
         std::isdigit(static_cast<unsigned char>(name[6])) &&
         std::isdigit(static_cast<unsigned char>(name[7])) && name.compare(8, 4, ".png") == 0);
    if (ours && std::find(kept.begin(), kept.end(), entry.path()) == kept.end())
      stale.push_back(entry.path());
  }
  for (const fs::path& path : stale) fs::remove(path, error);
}

}  // namespace

nlohmann::json report_json(const ScenarioResult& result) {
  return report_json(result, plan_pictures(result, false));
}

ReportFiles write_report(const ScenarioResult& result, const fs::path& directory) {
  if (directory.empty()) throw usage_error("the report directory is empty", "report_directory");
  // Everything that can fail for reasons other than the disk fails here, before any file exists.
  const std::vector<PlannedPicture> pictures = plan_pictures(result, true);
  const std::string json_text = report_json(result, pictures).dump(2) + "\n";
  const std::string markdown = report_markdown(result, pictures);
  std::vector<std::pair<std::string, std::string>> picture_names;
  for (const PlannedPicture& p : pictures) picture_names.emplace_back(p.file, p.caption);
  const std::string html = detail::report_html(result, picture_names);

  std::vector<fs::path> created_directories = create_directories_tracked(directory);
  std::vector<fs::path> written;
  ReportFiles files;
  try {
    if (!pictures.empty()) {
      auto more = create_directories_tracked(directory / "pictures");
      created_directories.insert(created_directories.end(), more.begin(), more.end());
    }
    for (const PlannedPicture& p : pictures) {
      const fs::path path = directory / p.file;
      p.write(path);
      written.push_back(path);
      files.pictures.push_back(path);
    }
    files.json = directory / "report.json";
    icub::write_file_atomically(files.json, json_text);
    written.push_back(files.json);
    files.markdown = directory / "report.md";
    icub::write_file_atomically(files.markdown, markdown);
    written.push_back(files.markdown);
    files.html = directory / "report.html";
    icub::write_file_atomically(files.html, html);
    written.push_back(files.html);
  } catch (...) {
    std::error_code ignored;
    for (const fs::path& path : written) fs::remove(path, ignored);
    for (auto it = created_directories.rbegin(); it != created_directories.rend(); ++it)
      fs::remove(*it, ignored);  // only removes them if empty
    throw;
  }
  remove_stale_pictures(directory / "pictures", files.pictures);
  return files;
}

}  // namespace icub::scenarios
