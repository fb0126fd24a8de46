// `icub-twin stability`: the paper's Fig. 5 experiment on a folder of images — how much each
// coder's codes change when the descriptor grid moves by a few pixels (recognition/stability.hpp).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <system_error>

#include "cli/command_registry.hpp"
#include "cli/option_flags.hpp"
#include "cli/path_checks.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "recognition/image.hpp"
#include "recognition/stability.hpp"

namespace icub::cli {
namespace {

namespace fs = std::filesystem;
using namespace icub::recognition;

struct StabilityArguments {
  std::string images;
  int shift = 2;
  std::string coders = "vq,sc,llc,bce";
  std::uint64_t seed = 1;
  std::string json;
  std::string plot;
  std::shared_ptr<OptionFlags<DictionaryOptions>> flags;
};

// Smaller than the paper's K = 1024, for speed.
DictionaryOptions default_dictionary() {
  DictionaryOptions options;
  options.size = 256;
  options.max_samples = 100'000;
  return options;
}

std::vector<std::string> image_files(const std::string& directory) {
  std::error_code error;
  if (!fs::is_directory(directory, error))
    throw usage_error("not a directory: " + directory, "--images");
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    if (!entry.is_regular_file()) continue;
    std::string extension = entry.path().extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
    if (extension == ".png" || extension == ".jpg" || extension == ".jpeg" || extension == ".ppm" ||
        extension == ".pgm")
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw usage_error("no images (png, jpg, jpeg, ppm, pgm) under " + directory, "--images");
  return files;
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

CoderOptions coder_options(const std::string& name) {
  CoderOptions options;
  try {
    options.type = parse_coder_type(name);
  } catch (Error& e) {
    throw e.field("--coders");
  }
  return options;
}

// Two bar charts side by side: msd (scaled to the largest) and support overlap in [0, 1].
void draw_plot(const std::vector<std::string>& names, const StabilityResult& result,
               const std::string& path) {
  const int panel_width = 360, height = 300, margin = 40;
  cv::Mat canvas(height, 2 * panel_width, CV_8UC3, cv::Scalar(255, 255, 255));
  double largest_msd = 1e-12;
  for (const auto& name : names) largest_msd = std::max(largest_msd, result.per_coder.at(name).msd);
  const cv::Scalar colours[] = {
      {200, 120, 40}, {60, 60, 220}, {60, 170, 60}, {30, 140, 230}, {150, 80, 160}};
  for (int panel = 0; panel < 2; ++panel) {
    const int left = panel * panel_width;
    cv::putText(canvas, panel == 0 ? "mean squared difference" : "support overlap (Jaccard)",
                {left + margin, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    cv::line(canvas, {left + margin, height - margin}, {left + panel_width - 10, height - margin},
             {0, 0, 0});
    const int slot = (panel_width - margin - 10) / static_cast<int>(names.size());
    for (size_t i = 0; i < names.size(); ++i) {
      const CodeStability& s = result.per_coder.at(names[i]);
      const double fraction = panel == 0 ? s.msd / largest_msd : s.support_overlap;
      const int bar = static_cast<int>(fraction * (height - 2 * margin - 20));
      const int x = left + margin + static_cast<int>(i) * slot + slot / 6;
      cv::rectangle(canvas, {x, height - margin - bar}, {x + 2 * slot / 3, height - margin},
                    colours[i % 5], cv::FILLED);
      std::ostringstream value;
      value.precision(3);
      value << (panel == 0 ? s.msd : s.support_overlap);
      cv::putText(canvas, value.str(), {x, height - margin - bar - 5}, cv::FONT_HERSHEY_SIMPLEX,
                  0.4, {0, 0, 0}, 1, cv::LINE_AA);
      cv::putText(canvas, names[i], {x, height - margin + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  {0, 0, 0}, 1, cv::LINE_AA);
    }
  }
  try {
    write_image_atomically(path, canvas, ImageFormat::png, {.png_compression = kPngFastest});
  } catch (const Error& e) {
    throw Error("cannot write the plot: " + e.message()).file(path);
  }
}

void run_stability(const StabilityArguments& arguments) {
  const std::vector<std::string> names = split_list(arguments.coders);
  if (names.empty()) throw usage_error("no coders given", "--coders");
  std::vector<CoderOptions> coder_choices;
  for (const auto& name : names) coder_choices.push_back(coder_options(name));
  StabilityOptions options;
  options.shift = arguments.shift;
  if (options.shift < 0) throw usage_error("the shift must be ≥ 0 pixels", "--shift");
  DictionaryOptions dictionary_options = default_dictionary();
  dictionary_options.seed = arguments.seed;
  arguments.flags->apply(dictionary_options);
  dictionary_options.max_samples =
      std::max(dictionary_options.max_samples, dictionary_options.size);
  arguments.flags->checked([&] { dictionary_options.check(); });

  const auto files = image_files(arguments.images);
  spdlog::info("stability: reading {} images under {}", files.size(), arguments.images);
  std::vector<cv::Mat> images;
  for (const auto& file : files) images.push_back(read_image(file));

  // The dictionary: k-means on the images' own (non-zero) descriptors.
  const DenseSift sift(options.sift);
  const Eigen::MatrixXf descriptors = sample_descriptors(
      images, sift, dictionary_options, {.spread_over_images = false, .image_names = files});
  spdlog::info("stability: k-means dictionary of {} atoms from {} descriptors (≤ {} sampled)",
               dictionary_options.size, descriptors.cols(), dictionary_options.max_samples);
  const auto dictionary =
      std::make_shared<const Dictionary>(learn_dictionary(descriptors, dictionary_options));

  std::vector<std::unique_ptr<Coder>> coders;
  std::vector<const Coder*> pointers;
  for (const auto& choice : coder_choices) {
    coders.push_back(make_coder(choice, dictionary));
    pointers.push_back(coders.back().get());
  }
  spdlog::info("stability: coding both grids (shift {} px) with {}", options.shift,
               arguments.coders);
  const StabilityResult result = measure_stability(images, pointers, options);

  nlohmann::json json;
  json["coders"] = nlohmann::json::object();
  for (size_t i = 0; i < names.size(); ++i) {
    const CodeStability& s = result.per_coder.at(coders[i]->name());
    json["coders"][names[i]] = {{"msd", s.msd},
                                {"normalized_msd", s.normalized_msd},
                                {"support_overlap", s.support_overlap}};
  }
  json["images"] = result.images;
  json["pairs"] = result.pairs;
  json["shift"] = options.shift;
  json["dict_size"] = dictionary_options.size;
  json["seed"] = arguments.seed;

  std::cout << "code stability over " << result.images << " images, grid shifted by "
            << options.shift << " px (" << result.pairs << " descriptor pairs):\n";
  for (size_t i = 0; i < names.size(); ++i) {
    const CodeStability& s = result.per_coder.at(coders[i]->name());
    std::cout << "  " << names[i] << ": msd " << s.msd << ", support overlap " << s.support_overlap
              << '\n';
  }
  if (!arguments.json.empty()) icub::write_file_atomically(arguments.json, json.dump(2) + "\n");
  if (!arguments.plot.empty()) {
    StabilityResult by_name = result;
    by_name.per_coder.clear();
    for (size_t i = 0; i < names.size(); ++i)
      by_name.per_coder[names[i]] = result.per_coder.at(coders[i]->name());
    draw_plot(names, by_name, arguments.plot);
  }
}

void register_stability_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "stability",
      "Code stability under a small grid shift (paper Fig. 5): dense SIFT on two grids shifted\n"
      "along x, per coder the mean squared difference of paired codes and the Jaccard overlap of\n"
      "their supports, averaged over the images (all png/jpg/jpeg/ppm/pgm files under --images).\n"
      "The dictionary is learned by k-means on the images' own descriptors.");
  auto arguments = std::make_shared<StabilityArguments>();
  command->add_option("--images", arguments->images, "Folder of images (searched recursively)")
      ->required()
      ->check(input_directory());
  command->add_option("--shift", arguments->shift, "Grid shift along x in pixels")
      ->capture_default_str();
  command
      ->add_option("--coders", arguments->coders,
                   std::string("Comma-separated: ").append(kCoderTypeNames.list(", ", ", ")))
      ->capture_default_str();
  arguments->flags = std::make_shared<OptionFlags<DictionaryOptions>>(
      *command, DictionaryOptions::table(), default_dictionary(),
      std::vector<FlagAlias>{{"dictionary.size", "--dict-size"},
                             {"dictionary.max_samples", "--dict-samples"}},
      std::vector<std::string>{"dictionary.size", "dictionary.max_samples"});
  command->add_option("--seed", arguments->seed, "Seed of the sampling and k-means++")
      ->capture_default_str();
  command->add_option("--json", arguments->json, "Write the result as JSON here")
      ->check(output_file());
  command->add_option("--plot", arguments->plot, "Draw a PNG bar plot here")->check(output_file());
  command->callback([arguments] { run_stability(*arguments); });
}

const CommandRegistration registration{"stability", register_stability_command};

}  // namespace
}  // namespace icub::cli
