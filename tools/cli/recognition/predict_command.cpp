// `icub-twin predict`: classify images with a pipeline saved by `icub-twin evaluate --model`.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <numeric>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "common/error.hpp"
#include "recognition/image.hpp"
#include "recognition/pipeline.hpp"

namespace icub::cli {
namespace {

using namespace icub::recognition;

struct PredictArguments {
  std::string model;
  std::vector<std::string> images;
  int top = 3;
};

void run_predict(const PredictArguments& a) {
  if (a.top < 1) throw usage_error("must be at least 1", "--top");
  const Pipeline pipeline = Pipeline::load(a.model);
  for (const auto& path : a.images) {
    const Prediction p = pipeline.predict(read_image(path));
    std::vector<int> order(p.scores.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int x, int y) { return p.scores[x] > p.scores[y]; });
    std::cout << path << ": " << p.name << "  (";
    const int shown = std::min<int>(a.top, static_cast<int>(order.size()));
    for (int i = 0; i < shown; ++i)
      std::cout << (i ? ", " : "") << pipeline.class_names()[order[i]] << ' ' << std::fixed
                << std::setprecision(3) << p.scores[order[i]];
    std::cout << ")\n";
  }
}

void register_predict_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "predict",
      "Classify images with a trained pipeline (saved by `evaluate --model FILE`):\n"
      "prints each image's label and its top class scores.");
  auto a = std::make_shared<PredictArguments>();
  command->add_option("--model", a->model, "Trained pipeline file")
      ->required()
      ->check(input_file());
  command->add_option("images", a->images, "Image files")->required()->check(input_file());
  command->add_option("--top", a->top, "How many class scores to print")->capture_default_str();
  command->callback([a] { run_predict(*a); });
}

const CommandRegistration registration{"predict", register_predict_command};

}  // namespace
}  // namespace icub::cli
