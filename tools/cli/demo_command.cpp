// `icub-twin demo`: the README's main job.
#include <spdlog/spdlog.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "cli/command_registry.hpp"
#include "common/error.hpp"
#include "scenarios/first_light.hpp"

namespace icub::cli {
namespace {

void register_demo_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "demo",
      "Run the main end-to-end job headless and print what it did. Until the on-the-fly scenario\n"
      "lands this is 'first light': simulate a table-top scene, render the camera off-screen, save "
      "it.");
  auto out = std::make_shared<std::string>("demo-frame.png");
  command->add_option("--out", *out, "Where to write the rendered frame (PNG)")
      ->capture_default_str();
  command->callback([out] {
    spdlog::info("simulating a table-top scene and rendering its camera off-screen");
    const auto result = scenarios::run_first_light(320, 240);
    if (!cv::imwrite(*out, result.rgb)) throw Error("cannot write the frame").file(*out);
    std::cout << "demo (first light): simulated " << result.simulated_seconds
              << " s of physics; the dropped box came to rest at z = " << result.object_height_m
              << " m on the table;\nrendered a 320x240 frame with " << result.gl_renderer
              << " (mean grey " << result.mean_intensity << ") and wrote it to " << *out << '\n';
  });
}

const CommandRegistration registration{"demo", register_demo_command};

}  // namespace
}  // namespace icub::cli
