// `icub-twin fidelity`: generates a preset's dataset per seed (datasets/dataset_generator.hpp),
// runs the paper's comparison on its crops (recognition/comparison.hpp) and prints the twin's
// accuracies beside the real sets' (scenarios/fidelity_report.hpp), as Markdown and JSON.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "cli/twin/generator_worker_command.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"
#include "recognition/comparison.hpp"
#include "recognition/dataset.hpp"
#include "scenarios/fidelity_report.hpp"

namespace icub::cli {
namespace {

namespace fs = std::filesystem;
using scenarios::FidelitySet;

struct FidelityArguments {
  std::string preset;
  std::string out;
  std::uint64_t seed = 1;
  int seeds = 1;
  int frames = 0;
  int jobs = 1;
  int dict_size = 1024;
  int dict_samples = 1'000'000;
  int threads = 0;
  double tolerance = 5.0;
  std::string scene;
  std::string markdown, json;
};

// A real set and where its twin stands in the generated dataset.
struct TwinSet {
  FidelitySet set;
  std::string train, test;  // crop folders below the dataset root
  std::string description;
};

std::vector<TwinSet> twin_sets(datasets::DatasetPreset preset) {
  if (preset == datasets::DatasetPreset::hello_icubworld)
    return {{FidelitySet::icubworld1_robot, "crops/robot/train", "crops/robot/test",
             "hello-icubworld crops/robot, train (day 1) -> test (day 2)"},
            {FidelitySet::icubworld1_human, "crops/human/train", "crops/human/test",
             "hello-icubworld crops/human, train (day 1) -> test (day 2)"}};
  return {{FidelitySet::categorization, "crops/train", "crops/categorization",
           "categorization crops/train (instances 1-3, day 1) -> crops/categorization (the new "
           "instance, day 2)"}};
}

datasets::GeneratorResult generate(const FidelityArguments& a, datasets::DatasetPreset preset,
                                   std::uint64_t seed, const fs::path& root) {
  datasets::GeneratorOptions options;
  options.preset = preset;
  options.out = root;
  options.seed = seed;
  options.frames = a.frames;
  options.jobs = a.jobs;
  options.resume = true;  // a second run reuses the complete sequences
  options.scene = a.scene;
  // Only the sets the comparison reads: 40 of categorization's 130 sequences.
  if (preset == datasets::DatasetPreset::categorization) options.sets = "train,categorization";
  if (options.jobs > 1) options.worker_command = generator_worker_command();
  options.notice = [](const std::string& line) { spdlog::info("{}", line); };
  spdlog::info("fidelity: generating {} (seed {}) into {}", a.preset, seed, root.string());
  datasets::GeneratorResult result = datasets::generate_dataset(
      options, datasets::exploration_session_factory(a.scene),
      [last = std::make_shared<double>(-1e9)](const icub::ProgressReport& r) {
        if (!r.finished && r.elapsed_s - *last < 10.0) return;
        *last = r.elapsed_s;
        spdlog::info("fidelity: generated {}/{} frames ({:.1f} frames/s)", r.done, r.total,
                     r.rate_per_s);
      });
  if (result.summary.sequences_skipped > 0)
    spdlog::info("fidelity: {} sequences were already complete in {} and are reused",
                 result.summary.sequences_skipped, root.string());
  return result;
}

void run_fidelity(const FidelityArguments& a) {
  // --preset is checked by its flag: the paper reports no figures on iCubWorld Transformations.
  const datasets::DatasetPreset preset = datasets::parse_preset(a.preset);
  recognition::ComparisonOptions options;
  options.dictionary.size = a.dict_size;
  options.dictionary.max_samples = std::max(a.dict_samples, a.dict_size);
  options.threads = a.threads;
  options.check();

  const std::vector<TwinSet> sets = twin_sets(preset);
  std::vector<std::vector<recognition::ComparisonReport>> runs(sets.size());
  for (int s = 0; s < a.seeds; ++s) {
    const std::uint64_t seed = a.seed + std::uint64_t(s);
    const fs::path root = fs::path(a.out) / (a.preset + "-seed" + std::to_string(seed));
    const datasets::GeneratorResult generated = generate(a, preset, seed, root);
    if (!generated.summary.sequences_missing.empty())
      throw Error("the dataset in " + root.string() + " is not complete").field("--out");
    for (std::size_t t = 0; t < sets.size(); ++t) {
      const recognition::ImageFolder train = recognition::scan_image_folder(root / sets[t].train);
      const recognition::ImageFolder test = recognition::scan_image_folder(root / sets[t].test);
      recognition::ComparisonOptions seeded = options;
      seeded.dictionary.seed = seeded.pooling.seed = seed;
      spdlog::info("fidelity: {} (seed {}): {} train / {} test crops", to_string(sets[t].set), seed,
                   train.items.size(), test.items.size());
      runs[t].push_back(recognition::run_comparison(
          train, test, seeded, [](const std::string& what, std::size_t done, std::size_t total) {
            spdlog::info("fidelity: {} ({}/{})", what, done, total);
          }));
    }
  }
  std::vector<scenarios::FidelityTable> tables;
  for (std::size_t t = 0; t < sets.size(); ++t)
    tables.push_back(
        scenarios::fidelity_table(sets[t].set, runs[t], sets[t].description, a.tolerance / 100.0));
  const std::string markdown = scenarios::to_markdown(tables);
  std::cout << markdown;
  if (!a.markdown.empty()) icub::write_file_atomically(a.markdown, markdown);
  if (!a.json.empty())
    icub::write_file_atomically(a.json, scenarios::to_json(tables).dump(2) + "\n");
}

void register_fidelity_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "fidelity",
      "The twin against the real iCubWorld sets: generate a preset's dataset (one per seed),\n"
      "run the paper's comparison on its crops (BOW, SC, LLC, BCE with max pooling; LLC with\n"
      "max, MWL, MLCW; BCE + MLCW; for iCubWorld 1.0 also the rows without spatial pyramid) and\n"
      "print each row beside the paper's accuracy on the real set, with the difference and\n"
      "whether MLCW's lift over max pooling is at least half the real one (docs/fidelity.md).\n"
      "  hello-icubworld  -> iCubWorld 1.0, robot mode and human mode (train day 1, test day 2)\n"
      "  categorization   -> the Categorization set: instances 1-3 -> the new instance\n"
      "                      (only its train and categorization sets are generated)\n"
      "Datasets are written to OUT/<preset>-seed<N> and reused by a second run.");
  auto a = std::make_shared<FidelityArguments>();
  command->add_option("--preset", a->preset, "hello-icubworld or categorization")
      ->required()
      ->check(CLI::IsMember({"hello-icubworld", "categorization"}));
  command->add_option("--out", a->out, "Folder for the generated datasets")->required();
  command->add_option("--seed", a->seed, "First seed (generation, dictionary, folds)")
      ->capture_default_str();
  command
      ->add_option("--seeds", a->seeds,
                   "Datasets generated with seeds seed, seed+1, ...: twin accuracies as mean ± "
                   "standard deviation")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  command
      ->add_option("--frames", a->frames,
                   "Frames per sequence (0: the preset's, as the real sets: 500 / 200)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  command->add_option("--jobs", a->jobs, "Generation worker processes")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  command->add_option("--dict-size", a->dict_size, "Dictionary size K (the paper's: 1024)")
      ->capture_default_str()
      ->check(CLI::Range(2, 65536));
  command
      ->add_option("--dict-samples", a->dict_samples,
                   "Descriptors sampled for k-means (the paper's: 1 M; fewer is quicker)")
      ->capture_default_str()
      ->check(CLI::Range(2, 100'000'000));
  command->add_option("--threads", a->threads, "Recognition threads (0: one per core)")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  command
      ->add_option("--tolerance", a->tolerance,
                   "Points a twin row may differ from the real figure and count as within")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  command->add_option("--scene", a->scene, "Scene file for generation (default: the preset's)")
      ->check(CLI::ExistingFile);
  command->add_option("--markdown", a->markdown, "Write the Markdown report here")
      ->check(output_file());
  command->add_option("--json", a->json, "Write the report as JSON here")->check(output_file());
  command->callback([a] { run_fidelity(*a); });
}

const CommandRegistration registration{"fidelity", register_fidelity_command};

}  // namespace
}  // namespace icub::cli
