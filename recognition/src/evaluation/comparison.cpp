// The method comparison of Tables 1–4 (see comparison.hpp).
#include "recognition/comparison.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "common/error.hpp"
#include "common/option_table.hpp"
#include "evaluation/comparison_stages.hpp"
#include "recognition/dictionary.hpp"

namespace icub::recognition {
namespace {

using Clock = std::chrono::steady_clock;

std::string levels_text(const std::vector<int>& levels) {
  std::string text;
  for (int l : levels) {
    if (!text.empty()) text += ',';
    text += std::to_string(l);
  }
  return text.empty() ? "-" : text;
}

}  // namespace

std::vector<MethodSpec> paper_comparison_methods() {
  using enum CoderType;
  using enum PoolingType;
  return {
      {"coding", vq, max, {0, 1, 2}},     {"coding", sc, max, {0, 1, 2}},
      {"coding", llc, max, {0, 1, 2}},    {"coding", bce, max, {0, 1, 2}},
      {"pooling", llc, mwl, {0, 1, 2}},   {"pooling", llc, mlcw, {0, 1, 2}},
      {"combined", bce, mlcw, {0, 1, 2}}, {"no pyramid", llc, max, {0}},
      {"no pyramid", llc, mwl, {0}},      {"no pyramid", llc, mlcw_fsr, {}},
  };
}

std::vector<MethodSpec> parse_methods(const std::string& text) {
  using enum CoderType;
  using enum PoolingType;
  if (text == "paper") return paper_comparison_methods();
  if (text == "lift")
    return {{"coding", llc, max, {0, 1, 2}},
            {"pooling", llc, mlcw, {0, 1, 2}},
            {"coding", bce, max, {0, 1, 2}},
            {"combined", bce, mlcw, {0, 1, 2}}};
  std::vector<MethodSpec> methods;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t plus = item.find('+');
    if (plus == std::string::npos)
      throw usage_error("'" + item + "' is not coder+pooling (e.g. llc+mlcw), paper or lift",
                        "methods");
    MethodSpec m;
    m.coder = kCoderTypeNames.parse(item.substr(0, plus));
    std::size_t at = item.find('@', plus);
    m.pooling = kPoolingTypeNames.parse(item.substr(plus + 1, at - std::min(at, plus + 1)));
    while (at != std::string::npos) {
      const std::size_t next = item.find('@', at + 1);
      const std::string setting =
          item.substr(at + 1, next == std::string::npos ? next : next - at - 1);
      const std::size_t equals = setting.find('=');
      if (equals == std::string::npos || equals == 0)
        throw usage_error("'" + setting + "' is not a row setting key=value (e.g. mlcw_level=3)",
                          "methods");
      m.settings.emplace_back(setting.substr(0, equals), setting.substr(equals + 1));
      at = next;
    }
    m.group = m.pooling == max ? "coding" : (m.coder == bce ? "combined" : "pooling");
    if (m.pooling == mlcw_fsr) m.levels.clear();
    methods.push_back(m);
    start = comma + 1;
  }
  return methods;
}

std::string MethodSpec::pooling_name() const {
  std::string name = to_string(pooling);
  if (!settings.empty()) name += ' ';
  for (const auto& [key, value] : settings) name += '@' + key + '=' + value;
  return name;
}

bool MethodSpec::single_image_groups() const {
  bool single = false;
  for (const auto& [key, value] : settings)
    if (key == "groups") single = value == "image";
  return single;
}

PoolingOptions MethodSpec::pooling_options(const PoolingOptions& shared) const {
  PoolingOptions p = shared;
  p.type = pooling;
  p.grids.clear();
  p.levels = levels.empty() ? std::vector<int>{0} : levels;
  for (const auto& [key, value] : settings) {
    if (key == "groups") {
      if (value != "image" && value != "layout")
        throw usage_error("groups is image or layout in a row setting, not '" + value + "'",
                          "methods");
      continue;
    }
    if (key == "type" || key == "levels" || key == "grids")
      throw usage_error("a row's " + key + " is set by its name, not by a setting", "methods");
    PoolingOptions::table().set(p, "pooling." + key, value);
  }
  return p;
}

void ComparisonOptions::check() const {
  PipelineOptions pipeline;
  pipeline.sift = sift;
  pipeline.dictionary = dictionary;
  pipeline.coder = coder;
  pipeline.pooling = pooling;
  pipeline.normalization = normalization;
  pipeline.classifier = classifier;
  pipeline.check();
  if (methods.empty()) throw usage_error("no method to compare", "methods");
  for (const auto& m : methods) m.pooling_options(pooling).check();
}

ComparisonReport run_comparison(const ImageFolder& train, const ImageFolder& test,
                                const ComparisonOptions& options, const Progress& progress) {
  options.check();
  if (train.class_names != test.class_names)
    throw Error("train and test folders have different classes").file(test.root);
  ComparisonReport report;
  report.class_names = train.class_names;
  report.dictionary_size = options.dictionary.size;
  const DenseSift sift(options.sift);
  const detail::DescribedSet train_set =
      detail::describe_folder(train, sift, options.threads, progress, "describing train images");
  const detail::DescribedSet test_set =
      detail::describe_folder(test, sift, options.threads, progress, "describing test images");
  report.n_train = static_cast<int>(train_set.descriptors.size());
  report.n_test = static_cast<int>(test_set.descriptors.size());

  const Eigen::MatrixXf sample = sample_descriptors(train_set.descriptors, options.dictionary);
  if (progress)
    progress("learning the dictionary from " + std::to_string(sample.cols()) + " descriptors", 0,
             1);
  const auto start = Clock::now();
  const auto dictionary =
      std::make_shared<const Dictionary>(learn_dictionary(sample, options.dictionary));
  report.dictionary_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();

  // Coder by coder (encodings shared by that coder's rows, then freed), rows in the given order.
  std::map<CoderType, std::vector<std::size_t>> rows_of;
  for (std::size_t r = 0; r < options.methods.size(); ++r)
    rows_of[options.methods[r].coder].push_back(r);
  report.rows.resize(options.methods.size());
  for (const auto& [coder_type, rows] : rows_of) {
    CoderOptions coder_options = options.coder;
    coder_options.type = coder_type;
    const auto coder = make_coder(coder_options, dictionary);
    const std::string name = to_string(coder_type);
    const detail::EncodedSet train_codes =
        detail::encode_all(*coder, train_set.descriptors, options.threads, progress,
                           "coding train images (" + name + ")");
    const detail::EncodedSet test_codes =
        detail::encode_all(*coder, test_set.descriptors, options.threads, progress,
                           "coding test images (" + name + ")");
    for (std::size_t r : rows) {
      const MethodSpec& method = options.methods[r];
      const PoolingOptions pooling = method.pooling_options(options.pooling);
      const std::string row_name = name + " + " + method.pooling_name();
      if (progress) progress("method " + row_name, r, options.methods.size());
      const std::vector<int> every_image_alone;  // no groups: each image its own fold unit
      const detail::PoolingOutcome outcome = detail::evaluate_pooling(
          pooling, options.normalization, options.classifier, train_set,
          method.single_image_groups() ? every_image_alone : train_set.groups, train_codes,
          test_set, test_codes, sample, report.class_names, options.threads, progress);
      MethodResult& result = report.rows[r];
      result.method = method;
      result.accuracy = outcome.evaluation.accuracy;
      result.mean_average_precision = outcome.evaluation.mean_average_precision;
      result.per_class_accuracy = outcome.evaluation.per_class_accuracy;
      result.times = {test_set.features_ms, test_codes.coding_ms, outcome.pooling_ms,
                      outcome.classify_ms};
      result.fit_ms = outcome.fit_ms;
      result.representation_dim = outcome.representation_dim;
      result.details = outcome.details;
      if (progress)
        progress("method " + row_name + ": accuracy " + std::to_string(result.accuracy), r + 1,
                 options.methods.size());
    }
  }
  return report;
}

void fit_pooler(Pooler& pooler, const Coder& coder, const std::vector<Descriptors>& train,
                const std::vector<int>& labels, int n_classes, int sample_cap, std::uint64_t seed) {
  if (!pooler.needs_fit()) return;
  const detail::EncodedSet codes = detail::encode_all(coder, train, 1, {}, "");
  pooler.fit({codes.encoded, labels, n_classes, sample_descriptors(train, sample_cap, seed)});
}

nlohmann::json to_json(const ComparisonReport& report, bool with_map) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : report.rows) {
    const bool external = !r.external.empty();
    nlohmann::json row = {
        {"group", r.method.group},
        {"coder", external ? r.external : to_string(r.method.coder)},
        {"pooling", external ? "" : r.method.pooling_name()},
        {"levels", external ? std::vector<int>{} : r.method.levels},
        {"accuracy", r.accuracy},
        {"timing_ms",
         {{"features", r.times.features_ms},
          {"coding", r.times.coding_ms},
          {"pooling", r.times.pooling_ms},
          {"classify", r.times.classify_ms},
          {"fit", r.fit_ms}}},
        {"representation_dim", r.representation_dim},
        {"details", r.details},
    };
    nlohmann::json per_class = nlohmann::json::object();
    for (std::size_t c = 0; c < r.per_class_accuracy.size() && c < report.class_names.size(); ++c)
      per_class[report.class_names[c]] = r.per_class_accuracy[c];
    row["per_class"] = per_class;
    if (with_map) row["mean_ap"] = r.mean_average_precision;
    rows.push_back(row);
  }
  return {{"dictionary_size", report.dictionary_size},
          {"n_train", report.n_train},
          {"n_test", report.n_test},
          {"dictionary_ms", report.dictionary_ms},
          {"rows", rows}};
}

std::string to_markdown(const ComparisonReport& report, bool with_map) {
  std::ostringstream out;
  out << std::fixed;
  out << "K = " << report.dictionary_size << ", " << report.n_train << " train / " << report.n_test
      << " test images; times in ms per test image.\n\n";
  out << "| group | coder | pooling | levels | accuracy (%) |" << (with_map ? " mAP (%) |" : "")
      << " features | coding | pooling | classify | dim |\n";
  out << "|---|---|---|---|---|" << (with_map ? "---|" : "") << "---|---|---|---|---|\n";
  for (const auto& r : report.rows) {
    const bool external = !r.external.empty();
    out << "| " << r.method.group << " | " << (external ? r.external : to_string(r.method.coder))
        << " | " << (external ? "—" : r.method.pooling_name()) << " | "
        << (external ? "—" : levels_text(r.method.levels)) << " | " << std::setprecision(1)
        << 100 * r.accuracy << " |";
    if (with_map) out << " " << 100 * r.mean_average_precision << " |";
    out << std::setprecision(2) << " " << r.times.features_ms << " | " << r.times.coding_ms << " | "
        << r.times.pooling_ms << " | " << r.times.classify_ms << " | " << r.representation_dim
        << " |\n";
  }
  return out.str();
}

namespace {

// Mean and sample standard deviation (0 for one value).
std::pair<double, double> mean_and_std(const std::vector<double>& values) {
  double mean = 0;
  for (const double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double squares = 0;
  for (const double v : values) squares += (v - mean) * (v - mean);
  const double std =
      values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  return {mean, std};
}

}  // namespace

std::vector<RowSpread> accuracy_spread(const std::vector<ComparisonReport>& reports) {
  if (reports.empty()) throw Error("no comparison to summarise").field("reports");
  const std::vector<MethodResult>& first = reports.front().rows;
  for (const ComparisonReport& report : reports) {
    if (report.rows.size() != first.size())
      throw Error("the comparisons do not have the same rows").field("reports");
    for (std::size_t r = 0; r < first.size(); ++r)
      if (report.rows[r].method.coder != first[r].method.coder ||
          report.rows[r].method.pooling != first[r].method.pooling ||
          report.rows[r].method.levels != first[r].method.levels ||
          report.rows[r].method.settings != first[r].method.settings ||
          report.rows[r].external != first[r].external)
        throw Error("the comparisons do not have the same rows").field("reports");
  }
  std::vector<RowSpread> spread;
  for (std::size_t r = 0; r < first.size(); ++r) {
    RowSpread row;
    row.method = first[r].method;
    row.external = first[r].external;
    std::vector<double> accuracies;
    for (const ComparisonReport& report : reports) accuracies.push_back(report.rows[r].accuracy);
    std::tie(row.mean, row.std) = mean_and_std(accuracies);
    for (std::size_t q = 0; q < first.size() && row.external.empty(); ++q) {
      const MethodSpec& m = first[q].method;
      if (q == r || !first[q].external.empty() || m.pooling != PoolingType::max ||
          !m.settings.empty() || m.coder != row.method.coder || m.levels != row.method.levels ||
          row.method.pooling == PoolingType::max)
        continue;
      std::vector<double> lifts;
      for (const ComparisonReport& report : reports)
        lifts.push_back(report.rows[r].accuracy - report.rows[q].accuracy);
      const auto [lift_mean, lift_std] = mean_and_std(lifts);
      row.lift_mean = lift_mean;
      row.lift_std = lift_std;
      row.reference = to_string(m.coder) + " + max";
      break;
    }
    spread.push_back(row);
  }
  return spread;
}

std::string to_markdown(const std::vector<RowSpread>& rows, int seeds) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "Accuracy over " << seeds << " seeds (mean ± sample standard deviation, %); lift: the "
      << "paired per-seed difference from the same coder with max pooling.\n\n";
  out << "| group | coder | pooling | levels | accuracy (%) | lift (points) |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const RowSpread& r : rows) {
    const bool external = !r.external.empty();
    out << "| " << r.method.group << " | " << (external ? r.external : to_string(r.method.coder))
        << " | " << (external ? "—" : r.method.pooling_name()) << " | "
        << (external ? "—" : levels_text(r.method.levels)) << " | " << 100 * r.mean << " ± "
        << 100 * r.std << " | ";
    if (r.lift_mean)
      out << std::showpos << 100 * *r.lift_mean << std::noshowpos << " ± " << 100 * *r.lift_std
          << " over " << r.reference;
    out << " |\n";
  }
  return out.str();
}

}  // namespace icub::recognition
