// `icub-twin compare`: the method comparison of the paper's Tables 1–4 on two image folders
// (recognition/comparison.hpp): coders with max pooling, poolings with LLC, BCE + MLCW, and the
// no-pyramid ablation — accuracy, per-stage times and representation sizes per row.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/command_registry.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "recognition/comparison.hpp"

namespace icub::cli {
namespace {

using namespace icub::recognition;

struct CompareArguments {
  std::string train;
  std::string test;
  int dict_size = 1024;
  int dict_samples = 1'000'000;
  std::uint64_t seed = 1;
  int mwl_clusters = 16;
  int mlcw_level = 4;
  std::string combine = "concat";
  bool map = false;
  int threads = 0;
  std::string json;
  std::string table;
};

void run_compare(const CompareArguments& a) {
  ComparisonOptions options;
  options.dictionary.size = a.dict_size;
  options.dictionary.max_samples = std::max(a.dict_samples, a.dict_size);
  options.dictionary.seed = a.seed;
  options.pooling.seed = a.seed;
  options.pooling.mwl_clusters = a.mwl_clusters;
  options.pooling.mlcw_level = a.mlcw_level;
  options.pooling.combine = a.combine;
  options.threads = a.threads;
  try {
    options.check();
  } catch (Error& e) {
    const std::string field = e.field().value_or("");
    if (field.find("size") != std::string::npos) throw e.field("--dict-size");
    if (field.find("mwl_clusters") != std::string::npos) throw e.field("--mwl-clusters");
    if (field.find("mlcw_level") != std::string::npos) throw e.field("--mlcw-level");
    if (field.find("combine") != std::string::npos) throw e.field("--combine");
    throw;
  }
  const ImageFolder train = scan_image_folder(a.train);
  const ImageFolder test = scan_image_folder(a.test);
  spdlog::info("compare: {} train / {} test images, {} classes, K = {}", train.items.size(),
               test.items.size(), train.class_names.size(), a.dict_size);
  const ComparisonReport report = run_comparison(
      train, test, options, [](const std::string& what, std::size_t done, std::size_t total) {
        spdlog::info("compare: {} ({}/{})", what, done, total);
      });
  const std::string table = to_markdown(report, a.map);
  std::cout << table;
  if (!a.json.empty()) icub::write_file_atomically(a.json, to_json(report, a.map).dump(2) + "\n");
  if (!a.table.empty()) icub::write_file_atomically(a.table, table);
}

void register_compare_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "compare",
      "Compare coding and pooling methods as in the paper's Tables 1-4: vq/sc/llc/bce with max\n"
      "pooling; max/mwl/mlcw with llc; bce + mlcw; and without spatial pyramid (max and mwl on\n"
      "level 0, mlcw feature-space only). Descriptors, dictionary and codes are computed once.");
  auto a = std::make_shared<CompareArguments>();
  command->add_option("--train", a->train, "Training image folder <root>/<class>/*")->required();
  command->add_option("--test", a->test, "Test image folder (same classes)")->required();
  command->add_option("--dict-size", a->dict_size, "Dictionary atoms K")->capture_default_str();
  command->add_option("--dict-samples", a->dict_samples, "Descriptors sampled for k-means")
      ->capture_default_str();
  command->add_option("--seed", a->seed, "Seed of sampling, k-means, folds")->capture_default_str();
  command->add_option("--mwl-clusters", a->mwl_clusters, "MWL feature-space clusters P")
      ->capture_default_str();
  command->add_option("--mlcw-level", a->mlcw_level, "MLCW mid-level pyramid level")
      ->capture_default_str();
  command->add_option("--combine", a->combine, "MLCW block weights: concat | mkl")
      ->capture_default_str();
  command->add_flag("--map", a->map, "Also report the mean average precision");
  command->add_option("--threads", a->threads, "Worker threads (0: one per core)")
      ->capture_default_str();
  command->add_option("--json", a->json, "Write the rows as JSON here");
  command->add_option("--table", a->table, "Write the Markdown table here");
  command->callback([a] { run_compare(*a); });
}

const CommandRegistration registration{"compare", register_compare_command};

}  // namespace
}  // namespace icub::cli
