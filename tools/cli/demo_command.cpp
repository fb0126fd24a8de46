// `icub-twin demo`: the README's main job — until the scenario runner lands, the table-top
// teaching path (scenarios/tabletop_teaching.hpp): the twin shows each table object from several
// viewpoints, the pipeline learns them and names unseen views. Writes report.json and a contact
// sheet of the test crops with the answers.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/command_registry.hpp"
#include "cli/version.hpp"
#include "common/error.hpp"
#include "scenarios/tabletop_teaching.hpp"
#include "sim/atomic_file.hpp"

namespace icub::cli {
namespace {

struct DemoArguments {
  std::string report_dir = "demo-report";
  scenarios::TabletopTeachingOptions teaching;
};

// Test crops in a grid, each captioned with the answer: green when right, red when wrong.
cv::Mat contact_sheet(const std::vector<scenarios::ViewCrop>& crops, int columns) {
  const int cell = 96, caption = 14;
  const int rows = (static_cast<int>(crops.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * (cell + caption), columns * cell, CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < crops.size(); ++i) {
    const int x = static_cast<int>(i) % columns * cell;
    const int y = static_cast<int>(i) / columns * (cell + caption);
    cv::Mat resized;
    cv::resize(crops[i].image, resized, {cell - 4, cell - 4}, 0, 0, cv::INTER_AREA);
    resized.copyTo(sheet(cv::Rect(x + 2, y + 2, cell - 4, cell - 4)));
    const bool right = crops[i].predicted == crops[i].truth;
    cv::putText(sheet, crops[i].predicted, {x + 3, y + cell + caption - 3},
                cv::FONT_HERSHEY_SIMPLEX, 0.38,
                right ? cv::Scalar(0, 140, 0) : cv::Scalar(0, 0, 220), 1, cv::LINE_AA);
  }
  return sheet;
}

void run_demo(const DemoArguments& arguments) {
  spdlog::info("demo: the iCub twin looks at each object on the table from several viewpoints,");
  spdlog::info("learns them (dense SIFT, BCE, max pooling, linear SVM) and names unseen views");
  int last_percent = -1;
  const auto result = scenarios::run_tabletop_teaching(
      arguments.teaching, [&](const std::string& what, int done, int total) {
        const int percent = 100 * done / std::max(total, 1);
        if (percent / 10 != last_percent / 10 || done == total) {
          spdlog::info("{} {}/{}", what, done, total);
          last_percent = percent;
        }
        if (done == total) last_percent = -1;
      });

  const std::filesystem::path dir(arguments.report_dir);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw Error("cannot create the report directory: " + error.message()).file(dir);
  const std::filesystem::path sheet_path = dir / "test-crops.png";
  if (!cv::imwrite(sheet_path.string(), contact_sheet(result.test_crops, 8))) {
    throw Error("cannot write the contact sheet").file(sheet_path.string());
  }
  nlohmann::json report = {
      {"demo", "tabletop-teaching"},
      {"version", ICUB_TWIN_VERSION},
      {"seed", arguments.teaching.seed},
      {"objects", result.objects},
      {"train_crops", result.train_crops},
      {"test_crops", result.test_crops.size()},
      {"accuracy", result.accuracy},
      {"per_object_accuracy", result.per_object_accuracy},
      {"timing_ms",
       {{"render_per_view", result.render_ms_per_view},
        {"train", result.train_ms},
        {"predict_per_crop", result.predict_ms_per_crop}}},
      {"gl_renderer", result.gl_renderer},
  };
  sim::write_file_atomically(dir / "report.json", report.dump(2) + "\n");

  std::cout << "demo (table-top teaching): " << result.objects.size() << " objects, "
            << result.train_crops << " training views, " << result.test_crops.size()
            << " test views from other viewpoints\n";
  for (const auto& [object, accuracy] : result.per_object_accuracy) {
    std::cout << "  " << object << ": " << static_cast<int>(100 * accuracy + 0.5)
              << "% named right\n";
  }
  std::cout << "accuracy " << static_cast<int>(1000 * result.accuracy + 0.5) / 10.0 << "% (chance "
            << static_cast<int>(1000.0 / result.objects.size() + 0.5) / 10.0 << "%); render "
            << static_cast<int>(result.render_ms_per_view * 10) / 10.0 << " ms/view with "
            << result.gl_renderer << ", predict "
            << static_cast<int>(result.predict_ms_per_crop * 10) / 10.0 << " ms/crop\n"
            << "report: " << (dir / "report.json").string() << ", crops: " << sheet_path.string()
            << "\n(the scenario runner with voting, reaction times and actions is issue 7)\n";
}

void register_demo_command(CLI::App& app) {
  auto arguments = std::make_shared<DemoArguments>();
  auto* command = app.add_subcommand(
      "demo",
      "The main end-to-end job, headless: the iCub twin looks at each object on the default\n"
      "table from several viewpoints (head and eyes fixating, the object turned), learns them "
      "with\n"
      "the recognition pipeline and names views it has not seen. Prints a summary; writes\n"
      "report.json and test-crops.png to --report.");
  command->add_option("--report", arguments->report_dir, "Directory for report.json and pictures")
      ->capture_default_str();
  command->add_option("--seed", arguments->teaching.seed, "Seed of every random choice")
      ->capture_default_str();
  command->add_option("--train-views", arguments->teaching.train_views, "Training views per object")
      ->capture_default_str();
  command->add_option("--test-views", arguments->teaching.test_views, "Test views per object")
      ->capture_default_str();
  command->add_option("--scene", arguments->teaching.scene_path,
                      "Scene YAML (default: models/scenes/tabletop.yaml)");
  command->callback([arguments] { run_demo(*arguments); });
}

const CommandRegistration registration{"demo", register_demo_command};

}  // namespace
}  // namespace icub::cli
