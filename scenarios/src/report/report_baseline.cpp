// Baselines: a run's metrics stored with tolerances, and the regressions of a later run against
// them (scenarios/scenario_report.hpp), for `icub-twin run --baseline FILE` in CI.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_errors.hpp"
#include "report/report_format.hpp"
#include "scenarios/scenario_report.hpp"

namespace icub::scenarios {
namespace {

constexpr const char* kFormat = "icub-twin-baseline/1";

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}
bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Compute timings measured on the machine (not simulated time): they depend on its load. A name
// is split into words at '_' and '.': "update_ms_class_2", "latency_ms.total", "fit_ms",
// "wall_s", "training_time_s" are timings; "reaction_time_s" (simulated) is not.
bool is_compute_timing(const std::string& metric) {
  std::vector<std::string> words(1);
  for (char c : metric) {
    if (c == '_' || c == '.')
      words.emplace_back();
    else
      words.back() += c;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "ms" || w == "latency" || w == "wall" || w == "compute") return true;
    if (w == "training" && i + 1 < words.size() && words[i + 1] == "time") return true;
  }
  return false;
}

RegressionDirection direction_from_string(const std::string& text, const std::string& source,
                                          const std::string& field) {
  if (text == "lower") return RegressionDirection::lower;
  if (text == "higher") return RegressionDirection::higher;
  if (text == "both") return RegressionDirection::both;
  throw Error("regression must be \"lower\", \"higher\" or \"both\", not \"" + text + "\"")
      .file(source)
      .field(field);
}

}  // namespace

std::string to_string(RegressionDirection direction) {
  switch (direction) {
    case RegressionDirection::lower:
      return "lower";
    case RegressionDirection::higher:
      return "higher";
    case RegressionDirection::both:
      return "both";
  }
  return "both";
}

void BaselineOptions::check() const {
  if (!(absolute_tolerance >= 0))
    throw Error("must be ≥ 0").field("BaselineOptions.absolute_tolerance");
  if (!(relative_tolerance >= 0))
    throw Error("must be ≥ 0").field("BaselineOptions.relative_tolerance");
  if (!(timing_relative_tolerance >= 0))
    throw Error("must be ≥ 0").field("BaselineOptions.timing_relative_tolerance");
}

RegressionDirection regression_direction(const ScenarioResult& result, const std::string& metric) {
  for (const CriterionResult& c : result.criteria) {
    if (c.metric != metric) continue;
    if (c.op == ">=" || c.op == ">") return RegressionDirection::lower;
    if (c.op == "<=" || c.op == "<") return RegressionDirection::higher;
    return RegressionDirection::both;
  }
  for (const char* better_high :
       {"accuracy", "iou", "success", "overlap", "cosine", "share", "count_correct"})
    if (contains(metric, better_high)) return RegressionDirection::lower;
  for (const char* better_low : {"time", "latency", "msd", "flicker", "error"})
    if (contains(metric, better_low)) return RegressionDirection::higher;
  if (ends_with(metric, "_ms") || ends_with(metric, "_s")) return RegressionDirection::higher;
  return RegressionDirection::both;
}

Baseline make_baseline(const ScenarioResult& result, const BaselineOptions& options) {
  options.check();
  Baseline baseline;
  baseline.scenario = result.name;
  baseline.seed = result.seed;
  baseline.realtime = result.realtime;
  for (const auto& [name, value] : result.metrics) {
    if (!std::isfinite(value)) continue;  // a NaN has no tolerance band
    BaselineMetric entry;
    entry.value = value;
    if (is_compute_timing(name)) {
      if (!options.include_compute_timings) continue;
      entry.tolerance = options.timing_relative_tolerance * std::fabs(value);
      entry.regression = RegressionDirection::higher;
    } else {
      entry.tolerance =
          std::max(options.absolute_tolerance, options.relative_tolerance * std::fabs(value));
      entry.regression = regression_direction(result, name);
    }
    // Four significant digits: a hand-editable file without 0.020000000000000004.
    char rounded[32];
    std::snprintf(rounded, sizeof(rounded), "%.4g", entry.tolerance);
    entry.tolerance = std::strtod(rounded, nullptr);
    baseline.metrics[name] = entry;
  }
  return baseline;
}

nlohmann::json to_json(const Baseline& baseline) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["scenario"] = baseline.scenario;
  if (baseline.seed) j["seed"] = *baseline.seed;
  if (baseline.realtime) j["realtime"] = *baseline.realtime;
  j["metrics"] = nlohmann::json::object();
  for (const auto& [name, m] : baseline.metrics)
    j["metrics"][name] = {
        {"value", m.value}, {"tolerance", m.tolerance}, {"regression", to_string(m.regression)}};
  return j;
}

Baseline baseline_from_json(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object()) throw Error("a baseline is a JSON object").file(source);
  if (!json.contains("format") || json["format"] != kFormat)
    throw Error(std::string("not a baseline file (\"format\" must be \"") + kFormat + "\")")
        .file(source)
        .field("format");
  Baseline baseline;
  if (json.contains("scenario")) {
    if (!json["scenario"].is_string())
      throw Error("must be a string").file(source).field("scenario");
    baseline.scenario = json["scenario"].get<std::string>();
  }
  if (json.contains("seed")) {
    if (!json["seed"].is_number_unsigned())
      throw Error("must be a non-negative integer").file(source).field("seed");
    baseline.seed = json["seed"].get<std::uint64_t>();
  }
  if (json.contains("realtime")) {
    if (!json["realtime"].is_boolean())
      throw Error("must be true or false").file(source).field("realtime");
    baseline.realtime = json["realtime"].get<bool>();
  }
  if (!json.contains("metrics") || !json["metrics"].is_object())
    throw Error("needs an object of metrics").file(source).field("metrics");
  for (const auto& [name, entry] : json["metrics"].items()) {
    const std::string field = "metrics." + name;
    if (!entry.is_object())
      throw Error("must be {\"value\", \"tolerance\", \"regression\"}").file(source).field(field);
    for (const auto& [key, ignored] : entry.items())
      if (key != "value" && key != "tolerance" && key != "regression")
        throw Error("unknown key \"" + key + "\"").file(source).field(field + "." + key);
    BaselineMetric m;
    if (!entry.contains("value") || !entry["value"].is_number())
      throw Error("needs a number").file(source).field(field + ".value");
    m.value = entry["value"].get<double>();
    if (entry.contains("tolerance")) {
      if (!entry["tolerance"].is_number() || entry["tolerance"].get<double>() < 0)
        throw Error("must be a number ≥ 0").file(source).field(field + ".tolerance");
      m.tolerance = entry["tolerance"].get<double>();
    }
    if (entry.contains("regression")) {
      if (!entry["regression"].is_string())
        throw Error("must be \"lower\", \"higher\" or \"both\"")
            .file(source)
            .field(field + ".regression");
      m.regression = direction_from_string(entry["regression"].get<std::string>(), source,
                                           field + ".regression");
    }
    baseline.metrics[name] = m;
  }
  return baseline;
}

Baseline read_baseline(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw usage_error("cannot open the baseline file", "baseline_file").file(file.string());
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw Error("not valid JSON: " + describe_json_error(e)).file(file.string());
  }
  return baseline_from_json(json, file.string());
}

void write_baseline(const ScenarioResult& result, const std::filesystem::path& file,
                    const BaselineOptions& options) {
  if (file.empty()) throw usage_error("the baseline file name is empty", "new_baseline_file");
  icub::write_file_atomically(file, to_json(make_baseline(result, options)).dump(2) + "\n");
}

std::vector<Regression> find_regressions(const ScenarioResult& result, const Baseline& baseline) {
  if (!baseline.scenario.empty() && baseline.scenario != result.name)
    throw usage_error("the baseline is for scenario '" + baseline.scenario + "', the run is '" +
                          result.name + "'",
                      "baseline_file");
  using detail::format_number;
  std::vector<Regression> regressions;
  for (const auto& [name, expected] : baseline.metrics) {
    Regression r{name, std::nullopt, expected, ""};
    const auto found = result.metrics.find(name);
    const std::string band =
        format_number(expected.value) + " ± " + format_number(expected.tolerance);
    if (found == result.metrics.end()) {
      r.message = name + " regressed: not produced by the run (baseline " + band + ")";
      regressions.push_back(r);
      continue;
    }
    r.actual = found->second;
    const double actual = found->second;
    // A little slack for values printed and parsed back through JSON.
    const double slack = 1e-9 * std::max(1.0, std::fabs(expected.value));
    const double low = expected.value - expected.tolerance - slack;
    const double high = expected.value + expected.tolerance + slack;
    const bool too_low = expected.regression != RegressionDirection::higher && actual < low;
    const bool too_high = expected.regression != RegressionDirection::lower && actual > high;
    if (!std::isfinite(actual)) {
      r.message = name + " regressed: " + format_number(actual) + " (baseline " + band + ")";
    } else if (too_low) {
      r.message =
          name + " regressed: " + format_number(actual) + " < " + format_number(expected.value) +
          " − " + format_number(expected.tolerance) +
          (expected.regression == RegressionDirection::both ? " (baseline)"
                                                            : " (baseline, lower is a regression)");
    } else if (too_high) {
      r.message = name + " regressed: " + format_number(actual) + " > " +
                  format_number(expected.value) + " + " + format_number(expected.tolerance) +
                  (expected.regression == RegressionDirection::both
                       ? " (baseline)"
                       : " (baseline, higher is a regression)");
    } else {
      continue;
    }
    regressions.push_back(r);
  }
  return regressions;
}

}  // namespace icub::scenarios
