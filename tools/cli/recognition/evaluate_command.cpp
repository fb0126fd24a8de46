// `icub-twin evaluate`: train the recognition pipeline on one image folder, test it on another,
// print accuracy and per-stage times, optionally write the JSON report, the confusion-matrix
// picture and the trained model (recognition/pipeline.hpp, recognition/evaluation.hpp).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command_registry.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "recognition/dataset.hpp"
#include "recognition/evaluation.hpp"
#include "recognition/mlcw_pooler.hpp"
#include "recognition/pipeline.hpp"

namespace icub::cli {
namespace {

using namespace icub::recognition;

struct EvaluateArguments {
  std::string train, test;
  std::string coder = "bce";
  std::string pooling = "max";
  std::string levels = "0,1,2";
  int dict_size = 1024;
  std::string dict = "kmeans";
  std::string scales = "16";
  float power = 1.0f;
  bool weighted = false;
  std::uint64_t seed = 1;
  std::string json, confusion, model;
  // Finer pipeline and training settings:
  int step = 4;
  bool approximate = false;
  std::string classifier = "svm";
  double c = 1.0;
  bool cross_validate = false;
  bool flip = false;
  int dict_samples = 1'000'000;
  int threads = 0;
  // Supervised pooling (MWL, MLCW):
  int mlcw_level = 4;
  int mwl_clusters = 16;
  std::string combine = "concat";
};

std::vector<int> parse_int_list(const std::string& text, const std::string& flag) {
  std::vector<int> values;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size())
      throw usage_error("expected a comma-separated list of integers, got '" + text + "'", flag);
    values.push_back(value);
  }
  if (values.empty()) throw usage_error("expected at least one integer", flag);
  return values;
}

// Flags → options; every bad value is a usage error naming its flag.
PipelineOptions pipeline_options(const EvaluateArguments& a) {
  PipelineOptions o;
  try {
    o.coder.type = parse_coder_type(a.coder);
  } catch (const Error&) {
    throw usage_error("unknown coder '" + a.coder + "' (expected vq, sc, llc or bce)", "--coder");
  }
  o.coder.bce_approximate = a.approximate;
  if (a.approximate && o.coder.type != CoderType::bce)
    throw usage_error("--approximate applies to the bce coder only", "--approximate");
  const auto names = pooler_names();
  if (std::find(names.begin(), names.end(), a.pooling) == names.end()) {
    std::string known;
    for (const auto& name : names) known += (known.empty() ? "" : ", ") + name;
    throw usage_error("unknown pooling '" + a.pooling + "' (expected " + known + ")", "--pooling");
  }
  o.pooling.type = a.pooling;
  o.pooling.levels = parse_int_list(a.levels, "--levels");
  if (a.dict_size < 2) throw usage_error("the dictionary needs at least 2 atoms", "--dict-size");
  o.dictionary.size = a.dict_size;
  if (a.dict == "kmeans")
    o.dictionary.method = DictionaryOptions::Method::kmeans;
  else if (a.dict == "random")
    o.dictionary.method = DictionaryOptions::Method::random;
  else
    throw usage_error("unknown dictionary '" + a.dict + "' (expected random or kmeans)", "--dict");
  if (a.dict_samples < a.dict_size)
    throw usage_error("needs at least as many samples as atoms", "--dict-samples");
  o.dictionary.max_samples = a.dict_samples;
  o.dictionary.seed = a.seed;
  o.classifier.seed = a.seed;
  o.pooling.seed = a.seed;
  o.pooling.mlcw_level = a.mlcw_level;
  o.pooling.mwl_clusters = a.mwl_clusters;
  o.pooling.combine = a.combine;
  o.sift.patch_sizes = parse_int_list(a.scales, "--scales");
  o.sift.step = a.step;
  o.normalization.power = a.power;
  o.classifier.weighted = a.weighted;
  o.classifier.type = a.classifier;
  o.classifier.c = a.c;
  o.classifier.cross_validate = a.cross_validate;
  o.augment_flip = a.flip;
  o.threads = a.threads;
  // Remaining range checks, renamed to the flag that set the field.
  const std::map<std::string, std::string> flag_of{{"sift.patch_sizes", "--scales"},
                                                   {"sift.step", "--step"},
                                                   {"pooling.levels", "--levels"},
                                                   {"pooling.mlcw_level", "--mlcw-level"},
                                                   {"pooling.mwl_clusters", "--mwl-clusters"},
                                                   {"pooling.combine", "--combine"},
                                                   {"normalization.power", "--power"},
                                                   {"dictionary.size", "--dict-size"},
                                                   {"classifier.type", "--classifier"},
                                                   {"classifier.c", "--c"},
                                                   {"dictionary.max_samples", "--dict-samples"}};
  try {
    o.check();
  } catch (const Error& e) {
    const auto found = flag_of.find(e.field().value_or(""));
    if (found == flag_of.end()) throw;
    throw usage_error(e.message(), found->second);
  }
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

void run_evaluate(const EvaluateArguments& a) {
  const PipelineOptions options = pipeline_options(a);
  const ImageFolder train_folder = scan_image_folder(a.train);
  const ImageFolder test_folder = scan_image_folder(a.test);
  if (test_folder.class_names != train_folder.class_names)
    throw usage_error("train and test folders must have the same class folders", "--test");
  spdlog::info("reading {} train and {} test images ({} classes)", train_folder.items.size(),
               test_folder.items.size(), train_folder.class_names.size());
  const auto train_images = load_images(train_folder, options.threads);

  const auto start = std::chrono::steady_clock::now();
  Pipeline pipeline(options);
  pipeline.fit(train_images, train_folder.labels(), train_folder.class_names, log_progress());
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
            << a.coder << (a.approximate ? "-ann" : "") << ", " << a.pooling << " pooling, K "
            << a.dict_size << ", " << train_folder.items.size() << " train / "
            << test_folder.items.size() << " test images, mean AP "
            << evaluation.mean_average_precision << ")\n"
            << std::setprecision(2) << "ms per image: features " << t.features_ms << ", coding "
            << t.coding_ms << ", pooling " << t.pooling_ms << ", classify " << t.classify_ms
            << " (training took " << train_seconds << " s)\n";
  for (std::size_t c = 0; c < evaluation.class_names.size(); ++c)
    std::cout << "  " << std::left << std::setw(16) << evaluation.class_names[c] << std::right
              << std::setprecision(3) << evaluation.per_class_accuracy[c] << '\n';

  if (!a.json.empty()) {
    nlohmann::json report = to_json(evaluation);
    report["n_train"] = train_folder.items.size();
    report["options"] = to_json(options);
    report["representation_dim"] = pipeline.representation_dimension();
    if (const auto* mlcw = dynamic_cast<const MlcwPooler*>(&pipeline.pooler())) {
      report["mlcw"] = {{"spatial_weight_dS", mlcw->spatial_weight()},
                        {"feature_space_weight_dP", 1.0 - mlcw->spatial_weight()},
                        {"mkl_validation", mlcw->mkl_validation()}};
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
  command->add_option("--train", a->train, "Training image folder <dir>/<class>/*")->required();
  command->add_option("--test", a->test, "Test image folder with the same classes")->required();
  command->add_option("--coder", a->coder, "vq | sc | llc | bce")->capture_default_str();
  command->add_option("--pooling", a->pooling, "max | avg | mwl | mlcw | mlcw-fsr")
      ->capture_default_str();
  command->add_option("--levels", a->levels, "Pyramid levels, comma-separated")
      ->capture_default_str();
  command->add_option("--mlcw-level", a->mlcw_level, "MLCW: pyramid level of the mid-level cells")
      ->capture_default_str();
  command->add_option("--mwl-clusters", a->mwl_clusters, "MWL: feature-space clusters P")
      ->capture_default_str();
  command->add_option("--combine", a->combine, "MLCW: concat | mkl (validated grid over d_S)")
      ->capture_default_str();
  command->add_option("--dict-size", a->dict_size, "Dictionary atoms K")->capture_default_str();
  command->add_option("--dict", a->dict, "random | kmeans")->capture_default_str();
  command->add_option("--scales", a->scales, "SIFT patch sizes, e.g. 16 or 8,16,24,32")
      ->capture_default_str();
  command->add_option("--power", a->power, "Power-normalisation exponent alpha in [0,1] (eq. 16)")
      ->capture_default_str();
  command->add_flag("--weighted", a->weighted, "Weighted SVM for unbalanced classes (eq. 17)");
  command->add_option("--seed", a->seed, "Seed of every random choice")->capture_default_str();
  command->add_option("--json", a->json, "Write the report as JSON to this file");
  command->add_option("--confusion", a->confusion, "Write the confusion matrix as a PNG");
  command->add_option("--model", a->model, "Save the trained pipeline to this file");
  command->add_option("--step", a->step, "Dense SIFT grid step in pixels")->capture_default_str();
  command->add_flag("--approximate", a->approximate, "BCE: kd-forest nearest atoms (c = 500)");
  command->add_option("--classifier", a->classifier, "svm | rls")->capture_default_str();
  command->add_option("--c", a->c, "SVM cost C")->capture_default_str();
  command->add_flag("--cross-validate", a->cross_validate, "Pick C by 5-fold cross-validation");
  command->add_flag("--flip", a->flip, "Augment training with horizontally flipped images");
  command->add_option("--dict-samples", a->dict_samples, "Descriptors sampled for the dictionary")
      ->capture_default_str();
  command->add_option("--threads", a->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  command->callback([a] { run_evaluate(*a); });
}

const CommandRegistration registration{"evaluate", register_evaluate_command};

}  // namespace
}  // namespace icub::cli
