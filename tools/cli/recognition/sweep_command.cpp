// `icub-twin sweep`: accuracy and coding time per coder against the dictionary size K
// (recognition/comparison.hpp, run_dictionary_sweep), with an optional OpenCV plot.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/command_registry.hpp"
#include "cli/option_flags.hpp"
#include "cli/path_checks.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "recognition/comparison.hpp"

namespace icub::cli {
namespace {

using namespace icub::recognition;

struct SweepArguments {
  std::string train;
  std::string test;
  std::string sizes = "256,1024,4096";
  std::string coders = "vq,sc,llc,bce";
  std::uint64_t seed = 1;
  std::string json;
  std::string plot;
  std::shared_ptr<OptionFlags<PipelineOptions>> flags;
};

const std::vector<std::string> kFields{"dictionary.max_samples", "threads"};
const std::vector<FlagAlias> kAliases{{"dictionary.max_samples", "--dict-samples"}};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

void run_sweep(const SweepArguments& a) {
  std::vector<int> sizes;
  for (const auto& item : split(a.sizes)) {
    try {
      std::size_t used = 0;
      sizes.push_back(std::stoi(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw usage_error("not a dictionary size: '" + item + "'", "--dict-sizes");
    }
    if (sizes.back() < 1) throw usage_error("dictionary sizes must be ≥ 1", "--dict-sizes");
  }
  if (sizes.empty()) throw usage_error("no dictionary size given", "--dict-sizes");
  std::vector<CoderType> coders;
  for (const auto& name : split(a.coders)) {
    try {
      coders.push_back(parse_coder_type(name));
    } catch (Error& e) {
      throw e.field("--coders");
    }
  }
  if (coders.empty()) throw usage_error("no coder given", "--coders");
  PipelineOptions given;
  given.dictionary.seed = a.seed;
  a.flags->apply(given);
  ComparisonOptions options;
  options.dictionary = given.dictionary;
  options.threads = given.threads;
  a.flags->checked([&] { options.check(); });
  const ImageFolder train = scan_image_folder(a.train);
  const ImageFolder test = scan_image_folder(a.test);
  const SweepReport report =
      run_dictionary_sweep(train, test, sizes, coders, options,
                           [](const std::string& what, std::size_t done, std::size_t total) {
                             spdlog::info("sweep: {} ({}/{})", what, done, total);
                           });
  std::cout << "| coder | K | accuracy (%) | coding (ms/image) |\n|---|---|---|---|\n";
  for (const auto& p : report.points)
    std::cout << "| " << to_string(p.coder) << " | " << p.dictionary_size << " | "
              << 100 * p.accuracy << " | " << p.coding_ms << " |\n";
  if (!a.json.empty()) icub::write_file_atomically(a.json, to_json(report).dump(2) + "\n");
  if (!a.plot.empty()) write_sweep_plot(report, a.plot);
}

void register_sweep_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "sweep",
      "Dictionary-size sweep: for each K and coder, accuracy (max pooling, levels 0,1,2) and\n"
      "coding time per image, showing how each coder's cost grows with K (BCE-ANN's does not).");
  auto a = std::make_shared<SweepArguments>();
  command->add_option("--train", a->train, "Training image folder <root>/<class>/*")
      ->required()
      ->check(input_directory());
  command->add_option("--test", a->test, "Test image folder (same classes)")
      ->required()
      ->check(input_directory());
  command->add_option("--dict-sizes", a->sizes, "Comma-separated dictionary sizes K")
      ->capture_default_str();
  command
      ->add_option("--coders", a->coders,
                   std::string("Comma-separated coders: ").append(kCoderTypeNames.list(", ", ", ")))
      ->capture_default_str();
  command->add_option("--seed", a->seed, "Seed of sampling and k-means")->capture_default_str();
  a->flags = std::make_shared<OptionFlags<PipelineOptions>>(*command, PipelineOptions::table(),
                                                            PipelineOptions{}, kAliases, kFields);
  command->add_option("--json", a->json, "Write the points as JSON here")->check(output_file());
  command->add_option("--plot", a->plot, "Draw accuracy and coding time against K (PNG)")
      ->check(output_file());
  command->callback([a] { run_sweep(*a); });
}

const CommandRegistration registration{"sweep", register_sweep_command};

}  // namespace
}  // namespace icub::cli
