// PipelineOptions: the per-stage check with "<stage>.<field>" names, and JSON both ways (for the
// model file and the CLI's --json report).
#include "common/error.hpp"
#include "recognition/pipeline.hpp"

namespace icub::recognition {
namespace {

using nlohmann::json;

// Runs a stage's check() and renames the field it reports to "<stage>.<field>".
template <typename Check>
void check_stage(const std::string& stage, Check&& check) {
  try {
    check();
  } catch (const Error& e) {
    std::string field = e.field().value_or("");
    if (field.rfind(stage + ".", 0) != 0) {
      const auto dot = field.rfind('.');
      field = stage + "." + (dot == std::string::npos ? field : field.substr(dot + 1));
    }
    Error renamed(e.message(), Error::Kind::bad_usage);
    renamed.field(field);
    throw renamed;
  }
}

std::string method_name(DictionaryOptions::Method method) {
  return method == DictionaryOptions::Method::kmeans ? "kmeans" : "random";
}
std::string algorithm_name(DictionaryOptions::KmeansAlgorithm algorithm) {
  return algorithm == DictionaryOptions::KmeansAlgorithm::elkan ? "elkan" : "ann";
}

}  // namespace

void PipelineOptions::check() const {
  check_stage("sift", [&] { sift.check(); });
  check_stage("dictionary", [&] { dictionary.check(); });
  check_stage("coder", [&] { coder.check(); });
  check_stage("pooling", [&] { pooling.check(); });
  check_stage("normalization", [&] { normalization.check(); });
  check_stage("classifier", [&] { classifier.check(); });
}

json to_json(const PipelineOptions& o) {
  json grids = json::array();
  for (const auto& g : o.pooling.grids) grids.push_back({g.cols, g.rows});
  return {
      {"sift",
       {{"step", o.sift.step},
        {"patch_sizes", o.sift.patch_sizes},
        {"gaussian_window", o.sift.gaussian_window},
        {"contrast_threshold", o.sift.contrast_threshold}}},
      {"dictionary",
       {{"method", method_name(o.dictionary.method)},
        {"size", o.dictionary.size},
        {"max_samples", o.dictionary.max_samples},
        {"algorithm", algorithm_name(o.dictionary.algorithm)},
        {"max_iterations", o.dictionary.max_iterations},
        {"seed", o.dictionary.seed}}},
      {"coder",
       {{"type", to_string(o.coder.type)},
        {"neighbours", o.coder.neighbours},
        {"lambda", o.coder.lambda},
        {"llc_ridge", o.coder.llc_ridge},
        {"bce_approximate", o.coder.bce_approximate},
        {"bce_comparisons", o.coder.bce_comparisons},
        {"bce_trees", o.coder.bce_trees}}},
      {"pooling",
       {{"type", o.pooling.type},
        {"levels", o.pooling.levels},
        {"grids", grids},
        {"mwl_clusters", o.pooling.mwl_clusters},
        {"mlcw_level", o.pooling.mlcw_level},
        {"mlcw_folds", o.pooling.mlcw_folds},
        {"mlcw_c", o.pooling.mlcw_c},
        {"combine", o.pooling.combine},
        {"seed", o.pooling.seed}}},
      {"normalization", {{"power", o.normalization.power}, {"l2", o.normalization.l2}}},
      {"classifier",
       {{"type", o.classifier.type},
        {"c", o.classifier.c},
        {"dual", o.classifier.dual},
        {"bias", o.classifier.bias},
        {"epsilon", o.classifier.epsilon},
        {"weighted", o.classifier.weighted},
        {"cross_validate", o.classifier.cross_validate},
        {"c_grid", o.classifier.c_grid},
        {"folds", o.classifier.folds},
        {"seed", o.classifier.seed},
        {"lambda", o.classifier.lambda}}},
      {"augment_flip", o.augment_flip},
      {"threads", o.threads},
  };
}

PipelineOptions pipeline_options_from_json(const json& j) {
  PipelineOptions o;
  std::string key;
  const auto at = [&](const json& parent, const std::string& stage,
                      const char* name) -> const json& {
    key = stage.empty() ? name : stage + "." + name;
    return parent.at(name);
  };
  try {
    const json& sift = at(j, "", "sift");
    at(sift, "sift", "step").get_to(o.sift.step);
    at(sift, "sift", "patch_sizes").get_to(o.sift.patch_sizes);
    at(sift, "sift", "gaussian_window").get_to(o.sift.gaussian_window);
    at(sift, "sift", "contrast_threshold").get_to(o.sift.contrast_threshold);
    const json& dictionary = at(j, "", "dictionary");
    o.dictionary.method = at(dictionary, "dictionary", "method").get<std::string>() == "random"
                              ? DictionaryOptions::Method::random
                              : DictionaryOptions::Method::kmeans;
    at(dictionary, "dictionary", "size").get_to(o.dictionary.size);
    at(dictionary, "dictionary", "max_samples").get_to(o.dictionary.max_samples);
    o.dictionary.algorithm = at(dictionary, "dictionary", "algorithm").get<std::string>() == "ann"
                                 ? DictionaryOptions::KmeansAlgorithm::ann
                                 : DictionaryOptions::KmeansAlgorithm::elkan;
    at(dictionary, "dictionary", "max_iterations").get_to(o.dictionary.max_iterations);
    at(dictionary, "dictionary", "seed").get_to(o.dictionary.seed);
    const json& coder = at(j, "", "coder");
    o.coder.type = parse_coder_type(at(coder, "coder", "type").get<std::string>());
    at(coder, "coder", "neighbours").get_to(o.coder.neighbours);
    at(coder, "coder", "lambda").get_to(o.coder.lambda);
    at(coder, "coder", "llc_ridge").get_to(o.coder.llc_ridge);
    at(coder, "coder", "bce_approximate").get_to(o.coder.bce_approximate);
    at(coder, "coder", "bce_comparisons").get_to(o.coder.bce_comparisons);
    at(coder, "coder", "bce_trees").get_to(o.coder.bce_trees);
    const json& pooling = at(j, "", "pooling");
    at(pooling, "pooling", "type").get_to(o.pooling.type);
    at(pooling, "pooling", "levels").get_to(o.pooling.levels);
    for (const auto& g : at(pooling, "pooling", "grids"))
      o.pooling.grids.push_back({g.at(0).get<int>(), g.at(1).get<int>()});
    at(pooling, "pooling", "mwl_clusters").get_to(o.pooling.mwl_clusters);
    at(pooling, "pooling", "mlcw_level").get_to(o.pooling.mlcw_level);
    at(pooling, "pooling", "mlcw_folds").get_to(o.pooling.mlcw_folds);
    at(pooling, "pooling", "mlcw_c").get_to(o.pooling.mlcw_c);
    at(pooling, "pooling", "combine").get_to(o.pooling.combine);
    at(pooling, "pooling", "seed").get_to(o.pooling.seed);
    const json& normalization = at(j, "", "normalization");
    at(normalization, "normalization", "power").get_to(o.normalization.power);
    at(normalization, "normalization", "l2").get_to(o.normalization.l2);
    const json& classifier = at(j, "", "classifier");
    at(classifier, "classifier", "type").get_to(o.classifier.type);
    at(classifier, "classifier", "c").get_to(o.classifier.c);
    at(classifier, "classifier", "dual").get_to(o.classifier.dual);
    at(classifier, "classifier", "bias").get_to(o.classifier.bias);
    at(classifier, "classifier", "epsilon").get_to(o.classifier.epsilon);
    at(classifier, "classifier", "weighted").get_to(o.classifier.weighted);
    at(classifier, "classifier", "cross_validate").get_to(o.classifier.cross_validate);
    at(classifier, "classifier", "c_grid").get_to(o.classifier.c_grid);
    at(classifier, "classifier", "folds").get_to(o.classifier.folds);
    at(classifier, "classifier", "seed").get_to(o.classifier.seed);
    at(classifier, "classifier", "lambda").get_to(o.classifier.lambda);
    at(j, "", "augment_flip").get_to(o.augment_flip);
    at(j, "", "threads").get_to(o.threads);
  } catch (const json::exception& e) {
    throw Error(std::string("bad or missing option: ") + e.what()).field(key);
  }
  return o;
}

}  // namespace icub::recognition
