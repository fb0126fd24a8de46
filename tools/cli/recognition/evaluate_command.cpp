// `icub-twin evaluate`: train the recognition pipeline on one image folder, test it on another,
// print accuracy and per-stage times, optionally write the JSON report, the confusion-matrix
// picture and the trained model (recognition/pipeline.hpp, recognition/evaluation.hpp).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/command_registry.hpp"
#include "cli/option_flags.hpp"
#include "cli/path_checks.hpp"
#include "cli/recognition/group_flag.hpp"
#include "cli/recognizer_flags.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/parallel_for.hpp"
#include "recognition/dataset.hpp"
#include "recognition/evaluation.hpp"
#include "recognition/mlcw_pooler.hpp"
#include "recognition/pipeline.hpp"
#include "scenarios/recognizer.hpp"
#include "scenarios/recognizer_evaluation.hpp"

namespace icub::cli {
namespace {

using namespace icub::recognition;

struct EvaluateArguments {
  std::string train, test;
  std::string json, confusion, model;
  std::uint64_t seed = 1;
  bool approximate = false;
  CLI::Option* seed_flag = nullptr;
  std::shared_ptr<OptionFlags<PipelineOptions>> flags;
  RecognizerFlags recognizer;
  GroupFlag groups;
};

// The short flags of the first versions of the command, kept working.
const std::vector<FlagAlias> kAliases{
    {"coder.type", "--coder"},
    {"pooling.type", "--pooling"},
    {"pooling.levels", "--levels"},
    {"pooling.mlcw_level", "--mlcw-level"},
    {"pooling.mwl_clusters", "--mwl-clusters"},
    {"pooling.combine", "--combine"},
    {"dictionary.size", "--dict-size"},
    {"dictionary.method", "--dict"},
    {"dictionary.max_samples", "--dict-samples"},
    {"sift.patch_sizes", "--scales"},
    {"sift.step", "--step"},
    {"normalization.power", "--power"},
    {"classifier.type", "--classifier"},
    {"classifier.c", "--c"},
    {"classifier.weighted", "--weighted"},
    {"classifier.cross_validate", "--cross-validate"},
    {"augment_flip", "--flip"},
};

// Flags → options: --seed first (it seeds the dictionary, the pooler and the classifier), then
// the table's flags, then --approximate; every bad value is a usage error naming its flag.
PipelineOptions pipeline_options(const EvaluateArguments& a) {
  PipelineOptions o;
  if (a.seed_flag->count() > 0) o.dictionary.seed = o.pooling.seed = o.classifier.seed = a.seed;
  a.flags->apply(o);
  if (a.approximate) {
    if (o.coder.type != CoderType::bce && o.coder.type != CoderType::bce_ann)
      throw usage_error("applies to the bce coder only", "--approximate");
    o.coder.type = CoderType::bce_ann;
  }
  a.flags->checked([&] { o.check(); });
  return o;
}

Progress log_progress() {
  return [](const std::string& what, std::size_t done, std::size_t total) {
    if (total <= 1)
      spdlog::info("{}", what);
    else
      spdlog::info("{} {}/{}", what, done, total);
  };
}

void print_per_class(const Evaluation& evaluation) {
  for (std::size_t c = 0; c < evaluation.class_names.size(); ++c)
    std::cout << "  " << std::left << std::setw(16) << evaluation.class_names[c] << std::right
              << std::setprecision(3) << evaluation.per_class_accuracy[c] << '\n';
}

// MLCW's mid-level confidences on at most kAgreementImages images spread over the set (training
// images get their cross-fitted weights: mlcw_pooler.hpp).
constexpr std::size_t kAgreementImages = 300;

MidLevelAgreement mid_level_agreement(const Pipeline& pipeline, const MlcwPooler& mlcw,
                                      const std::vector<cv::Mat>& images,
                                      const std::vector<int>& labels) {
  const std::size_t stride =
      std::max<std::size_t>(1, (images.size() + kAgreementImages - 1) / kAgreementImages);
  std::vector<int> sampled_labels;
  for (std::size_t i = 0; i < images.size(); i += stride) sampled_labels.push_back(labels[i]);
  std::vector<EncodedImage> encoded(sampled_labels.size());
  parallel_for(encoded.size(), pipeline.options().threads,
               [&](std::size_t k) { encoded[k] = pipeline.encode(images[k * stride]); });
  return mlcw.agreement(encoded, sampled_labels);
}

void print_agreement(const MidLevelAgreement& train, const MidLevelAgreement& test) {
  std::cout << std::setprecision(3) << "MLCW mid-level confidences, train (cross-fitted) / test: "
            << "own class " << train.own << " / " << test.own << ", best other class "
            << train.best_other << " / " << test.best_other << ", own class on top in "
            << std::setprecision(1) << 100 * train.own_on_top << "% / " << 100 * test.own_on_top
            << "% of cells (" << train.images << " / " << test.images << " images)\n";
}

// The same folders through another recognizer (--recognizer-command/--recognizer-plugin): every
// training image taught, every test image asked, scored as the pipeline is.
void run_evaluate_recognizer(const EvaluateArguments& a, const PipelineOptions& options) {
  if (!a.model.empty())
    throw usage_error("saves the built-in pipeline; an external recognizer keeps its own model",
                      "--model");
  const ImageFolder train_folder = scan_image_folder(a.train);
  const ImageFolder test_folder = scan_image_folder(a.test);
  if (test_folder.class_names != train_folder.class_names)
    throw usage_error("train and test folders must have the same class folders", "--test");
  scenarios::ScenarioSpec spec;
  spec.pipeline = options;
  a.recognizer.apply(spec);
  const auto recognizer = scenarios::make_recognizer(spec);
  const scenarios::RecognizerDescription described = recognizer->describe();
  const auto train_images = load_images(train_folder, options.threads);
  const auto test_images = load_images(test_folder, options.threads);
  const scenarios::RecognizerRun run =
      scenarios::run_recognizer(*recognizer, train_images, train_folder.labels(),
                                train_folder.class_names, test_images, log_progress());
  const Evaluation evaluation =
      evaluate(test_folder.labels(), run.predictions, test_folder.class_names);
  std::cout << std::fixed << std::setprecision(4) << "accuracy " << evaluation.accuracy
            << " (recognizer " << described.name << " " << described.version << ", "
            << train_folder.items.size() << " train / " << test_folder.items.size()
            << " test images, mean AP " << evaluation.mean_average_precision << ")\n"
            << std::setprecision(2) << "ms per image: classify " << evaluation.mean_times.total_ms()
            << " (round trip, measured here; teaching took " << run.teach_ms / 1000 << " s)\n";
  print_per_class(evaluation);
  if (!a.json.empty()) {
    nlohmann::json report = to_json(evaluation);
    report["n_train"] = train_folder.items.size();
    report["recognizer"] = {
        {"name", described.name}, {"version", described.version}, {"settings", described.settings}};
    report["teach_seconds"] = run.teach_ms / 1000;
    icub::write_file_atomically(a.json, report.dump(2) + "\n");
  }
  if (!a.confusion.empty()) write_confusion_png(evaluation, a.confusion);
}

void run_evaluate(const EvaluateArguments& a) {
  const PipelineOptions options = pipeline_options(a);
  if (a.recognizer.given()) return run_evaluate_recognizer(a, options);
  ImageFolder train_folder = scan_image_folder(a.train);
  a.groups.apply(train_folder);
  const ImageFolder test_folder = scan_image_folder(a.test);
  if (test_folder.class_names != train_folder.class_names)
    throw usage_error("train and test folders must have the same class folders", "--test");
  spdlog::info("reading {} train and {} test images ({} classes)", train_folder.items.size(),
               test_folder.items.size(), train_folder.class_names.size());
  const auto train_images = load_images(train_folder, options.threads);

  const auto start = std::chrono::steady_clock::now();
  Pipeline pipeline(options);
  pipeline.fit(train_images, train_folder.labels(), train_folder.class_names, log_progress(),
               train_folder.groups());
  const double train_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!a.model.empty()) {
    pipeline.save(a.model);
    spdlog::info("saved the trained pipeline to {}", a.model);
  }

  const auto test_images = load_images(test_folder, options.threads);
  const auto predictions = pipeline.predict_all(test_images, log_progress());
  const Evaluation evaluation =
      evaluate(test_folder.labels(), predictions, test_folder.class_names);

  const StageTimes& t = evaluation.mean_times;
  std::cout << std::fixed << std::setprecision(4) << "accuracy " << evaluation.accuracy << " ("
            << to_string(options.coder.type) << ", " << to_string(options.pooling.type)
            << " pooling, K " << options.dictionary.size << ", " << train_folder.items.size()
            << " train / " << test_folder.items.size() << " test images, mean AP "
            << evaluation.mean_average_precision << ")\n"
            << std::setprecision(2) << "ms per image: features " << t.features_ms << ", coding "
            << t.coding_ms << ", pooling " << t.pooling_ms << ", classify " << t.classify_ms
            << " (training took " << train_seconds << " s)\n";
  print_per_class(evaluation);
  const auto* mlcw = dynamic_cast<const MlcwPooler*>(&pipeline.pooler());
  std::optional<std::pair<MidLevelAgreement, MidLevelAgreement>> agreement;
  if (mlcw != nullptr && train_folder.class_names.size() > 1) {
    agreement = {mid_level_agreement(pipeline, *mlcw, train_images, train_folder.labels()),
                 mid_level_agreement(pipeline, *mlcw, test_images, test_folder.labels())};
    print_agreement(agreement->first, agreement->second);
  }

  if (!a.json.empty()) {
    nlohmann::json report = to_json(evaluation);
    report["n_train"] = train_folder.items.size();
    report["options"] = to_json(options);
    report["representation_dim"] = pipeline.representation_dimension();
    if (mlcw != nullptr) {
      report["mlcw"] = {{"spatial_weight_dS", mlcw->spatial_weight()},
                        {"feature_space_weight_dP", 1.0 - mlcw->spatial_weight()},
                        {"mkl_validation", mlcw->mkl_validation()}};
      if (agreement)
        report["mlcw"]["mid_level_agreement"] = {{"train", to_json(agreement->first)},
                                                 {"test", to_json(agreement->second)}};
    }
    report["train_seconds"] = train_seconds;
    icub::write_file_atomically(a.json, report.dump(2) + "\n");
  }
  if (!a.confusion.empty()) write_confusion_png(evaluation, a.confusion);
}

void register_evaluate_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "evaluate",
      "Train the recognition pipeline (dense SIFT -> coding -> spatial-pyramid pooling -> linear\n"
      "SVM) on an image folder <train>/<class>/*.jpg and report accuracy and per-stage times on\n"
      "another folder with the same classes.");
  auto a = std::make_shared<EvaluateArguments>();
  command->add_option("--train", a->train, "Training image folder <dir>/<class>/*")
      ->required()
      ->check(input_directory());
  command->add_option("--test", a->test, "Test image folder with the same classes")
      ->required()
      ->check(input_directory());
  command->add_option("--json", a->json, "Write the report as JSON to this file")
      ->check(output_file());
  command->add_option("--confusion", a->confusion, "Write the confusion matrix as a PNG")
      ->check(output_file());
  command->add_option("--model", a->model, "Save the trained pipeline to this file")
      ->check(output_file());
  a->seed_flag = command
                     ->add_option("--seed", a->seed,
                                  "Seed of every random choice (dictionary.seed, pooling.seed and "
                                  "classifier.seed)")
                     ->capture_default_str();
  command->add_flag("--approximate", a->approximate, "Same as --coder.type bce-ann");
  a->flags = std::make_shared<OptionFlags<PipelineOptions>>(*command, PipelineOptions::table(),
                                                            PipelineOptions{}, kAliases);
  a->recognizer.add_to(*command);
  a->groups.add_to(*command);
  command->callback([a] { run_evaluate(*a); });
}

const CommandRegistration registration{"evaluate", register_evaluate_command};

}  // namespace
}  // namespace icub::cli
