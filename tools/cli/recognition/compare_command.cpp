// `icub-twin compare`: the method comparison of the paper's Tables 1–4 on two image folders
// (recognition/comparison.hpp): coders with max pooling, poolings with LLC, BCE + MLCW, and the
// no-pyramid ablation — accuracy, per-stage times and representation sizes per row.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/command_registry.hpp"
#include "cli/option_flags.hpp"
#include "cli/path_checks.hpp"
#include "cli/recognition/group_flag.hpp"
#include "cli/recognizer_flags.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "recognition/comparison.hpp"
#include "recognition/dataset.hpp"
#include "recognition/evaluation.hpp"
#include "scenarios/recognizer.hpp"
#include "scenarios/recognizer_evaluation.hpp"

namespace icub::cli {
namespace {

using namespace icub::recognition;

struct CompareArguments {
  std::vector<std::string> train;  // one or more pairs with `test`
  std::vector<std::string> test;
  std::uint64_t seed = 1;
  int seeds = 1;
  bool map = false;
  std::string json;
  std::string table;
  std::string methods = "paper";
  std::shared_ptr<OptionFlags<PipelineOptions>> flags;
  RecognizerFlags recognizer;
  GroupFlag groups;
};

// The row of another recognizer on the same folders: taught the training images, asked the test
// images, scored as the pipeline's rows are (its time is the round trip, all in classify).
MethodResult external_row(const CompareArguments& a, const ImageFolder& train,
                          const ImageFolder& test, int threads) {
  scenarios::ScenarioSpec spec;
  a.recognizer.apply(spec);
  const auto recognizer = scenarios::make_recognizer(spec);
  const scenarios::RecognizerDescription described = recognizer->describe();
  const scenarios::RecognizerRun run =
      scenarios::run_recognizer(*recognizer, load_images(train, threads), train.labels(),
                                train.class_names, load_images(test, threads));
  const Evaluation evaluation = evaluate(test.labels(), run.predictions, test.class_names);
  MethodResult row;
  row.method.group = "external";
  row.external = described.name + (described.version.empty() ? "" : " " + described.version);
  row.accuracy = evaluation.accuracy;
  row.mean_average_precision = evaluation.mean_average_precision;
  row.per_class_accuracy = evaluation.per_class_accuracy;
  row.times = evaluation.mean_times;
  row.fit_ms = run.teach_ms;
  return row;
}

// The pipeline options the comparison takes (the methods fix the coder and pooling types).
const std::vector<std::string> kFields{
    "dictionary.size",    "dictionary.max_samples", "pooling.mwl_clusters", "pooling.mlcw_level",
    "pooling.mlcw_folds", "pooling.mlcw_c",         "pooling.combine",      "threads"};
const std::vector<FlagAlias> kAliases{{"dictionary.size", "--dict-size"},
                                      {"dictionary.max_samples", "--dict-samples"},
                                      {"pooling.mwl_clusters", "--mwl-clusters"},
                                      {"pooling.mlcw_level", "--mlcw-level"},
                                      {"pooling.combine", "--combine"}};

// MLCW rows' mid-level confidences, training images (cross-fitted) against test images: they
// should agree when the cross-fitting does not leak (recognition/mlcw_pooler.hpp).
std::string agreement_lines(const std::vector<ComparisonReport>& reports, std::uint64_t seed) {
  std::ostringstream out;
  out << std::fixed;
  for (std::size_t s = 0; s < reports.size(); ++s)
    for (const MethodResult& row : reports[s].rows) {
      if (!row.details.contains("mid_level_agreement")) continue;
      const auto& train = row.details["mid_level_agreement"]["train"];
      const auto& test = row.details["mid_level_agreement"]["test"];
      if (out.tellp() == 0) out << "\nMLCW mid-level confidences, train (cross-fitted) / test:\n";
      out << "- seed " << seed + s << ", " << to_string(row.method.coder) << " + "
          << row.method.pooling_name() << ": own class " << std::setprecision(3)
          << train["own"].get<double>() << " / " << test["own"].get<double>()
          << ", best other class " << train["best_other"].get<double>() << " / "
          << test["best_other"].get<double>() << ", own class on top in " << std::setprecision(1)
          << 100 * train["own_on_top"].get<double>() << "% / "
          << 100 * test["own_on_top"].get<double>() << "% of cells\n";
    }
  return out.str();
}

void run_compare(const CompareArguments& a) {
  PipelineOptions given;
  given.dictionary.seed = given.pooling.seed = a.seed;
  a.flags->apply(given);
  given.dictionary.max_samples = std::max(given.dictionary.max_samples, given.dictionary.size);
  ComparisonOptions options;
  options.dictionary = given.dictionary;
  options.pooling = given.pooling;
  options.threads = given.threads;
  try {
    options.methods = parse_methods(a.methods);
  } catch (const Error& e) {
    throw usage_error(e.message(), "--methods");
  }
  a.flags->checked([&] { options.check(); });
  if (a.train.size() != a.test.size())
    throw usage_error("give one --test per --train (" + std::to_string(a.train.size()) +
                          " --train, " + std::to_string(a.test.size()) + " --test)",
                      "--test");
  if (a.recognizer.given() && a.train.size() > 1)
    throw usage_error("an external recognizer is compared on one --train/--test pair",
                      "--recognizer-command");
  // One comparison per pair and seed (dictionary sample, k-means, folds): run i has seed + i, so
  // pairs generated with seeds 1, 2, 3 and --seed 1 vary the generation and the dictionary alike.
  const std::size_t runs = a.train.size() * static_cast<std::size_t>(a.seeds);
  std::vector<ComparisonReport> reports;
  for (std::size_t p = 0; p < a.train.size(); ++p) {
    ImageFolder train = scan_image_folder(a.train[p]);
    a.groups.apply(train);
    const ImageFolder test = scan_image_folder(a.test[p]);
    spdlog::info("compare: {} train / {} test images, {} classes, K = {}", train.items.size(),
                 test.items.size(), train.class_names.size(), options.dictionary.size);
    for (int s = 0; s < a.seeds; ++s) {
      ComparisonOptions seeded = options;
      seeded.dictionary.seed = seeded.pooling.seed = a.seed + reports.size();
      if (runs > 1)
        spdlog::info("compare: seed {} ({} of {})", seeded.dictionary.seed, reports.size() + 1,
                     runs);
      reports.push_back(run_comparison(
          train, test, seeded, [](const std::string& what, std::size_t done, std::size_t total) {
            spdlog::info("compare: {} ({}/{})", what, done, total);
          }));
    }
    if (a.recognizer.given()) {
      spdlog::info("compare: the external recognizer on the same folders");
      const MethodResult row = external_row(a, train, test, options.threads);
      for (ComparisonReport& report : reports) report.rows.push_back(row);
    }
  }
  std::string table = to_markdown(reports.front(), a.map);
  nlohmann::json json = to_json(reports.front(), a.map);
  if (reports.size() > 1) {
    const std::vector<RowSpread> spread = accuracy_spread(reports);
    const int count = static_cast<int>(reports.size());
    table = to_markdown(spread, count);
    json = {{"seeds", count}, {"first_seed", a.seed}, {"reports", nlohmann::json::array()}};
    for (const ComparisonReport& report : reports)
      json["reports"].push_back(to_json(report, a.map));
    for (const RowSpread& r : spread) {
      nlohmann::json row = {{"group", r.method.group},
                            {"coder", r.external.empty() ? to_string(r.method.coder) : r.external},
                            {"pooling", r.external.empty() ? r.method.pooling_name() : ""},
                            {"accuracy_mean", r.mean},
                            {"accuracy_std", r.std}};
      if (r.lift_mean)
        row["lift"] = {{"over", r.reference}, {"mean", *r.lift_mean}, {"std", *r.lift_std}};
      json["spread"].push_back(row);
    }
  }
  table += agreement_lines(reports, a.seed);
  std::cout << table;
  if (!a.json.empty()) icub::write_file_atomically(a.json, json.dump(2) + "\n");
  if (!a.table.empty()) icub::write_file_atomically(a.table, table);
}

void register_compare_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "compare",
      "Compare coding and pooling methods as in the paper's Tables 1-4: vq/sc/llc/bce with max\n"
      "pooling; max/mwl/mlcw with llc; bce + mlcw; and without spatial pyramid (max and mwl on\n"
      "level 0, mlcw feature-space only). Descriptors, dictionary and codes are computed once.");
  auto a = std::make_shared<CompareArguments>();
  command
      ->add_option("--train", a->train,
                   "Training image folder <root>/<class>/*; repeat --train/--test for more pairs "
                   "(e.g. twin sets generated with seeds 1, 2, 3): one comparison each, summarised "
                   "as with --seeds")
      ->required()
      ->check(input_directory());
  command->add_option("--test", a->test, "Test image folder (same classes), one per --train")
      ->required()
      ->check(input_directory());
  command->add_option("--seed", a->seed, "Seed of sampling, k-means, folds")->capture_default_str();
  command
      ->add_option("--seeds", a->seeds,
                   "Repeat with seeds seed, seed+1, ...: accuracy as mean ± standard deviation and "
                   "each pooling's paired lift over max pooling")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  a->flags = std::make_shared<OptionFlags<PipelineOptions>>(*command, PipelineOptions::table(),
                                                            PipelineOptions{}, kAliases, kFields);
  command
      ->add_option("--methods", a->methods,
                   "The rows: 'paper' (all ten), 'lift' (llc and bce, each with max and mlcw) or "
                   "a comma list of coder+pooling such as llc+max,llc+mlcw (levels 0,1,2), each "
                   "with optional settings of its own for an ablation: "
                   "llc+mlcw@mlcw_level=3@mlcw_c=10@combine=mkl@groups=image (descriptors, "
                   "dictionary and codes are shared by all rows)")
      ->capture_default_str();
  command->add_flag("--map", a->map, "Also report the mean average precision");
  command->add_option("--json", a->json, "Write the rows as JSON here")->check(output_file());
  command->add_option("--table", a->table, "Write the Markdown table here")->check(output_file());
  a->recognizer.add_to(*command);
  a->groups.add_to(*command);
  command->callback([a] { run_compare(*a); });
}

const CommandRegistration registration{"compare", register_compare_command};

}  // namespace
}  // namespace icub::cli
