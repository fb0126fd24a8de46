// Criteria: comparing a metric with its threshold (scenarios/scenario_report.hpp).
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "report/report_format.hpp"
#include "scenarios/scenario_report.hpp"

namespace icub::scenarios {
namespace {

bool nearly_equal(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

}  // namespace

bool ScenarioResult::success() const {
  return !criteria.empty() &&
         std::all_of(criteria.begin(), criteria.end(), [](const auto& c) { return c.success; });
}

bool is_criterion_op(const std::string& op) {
  return op == ">=" || op == ">" || op == "<=" || op == "<" || op == "==" || op == "!=";
}

bool compare(double actual, const std::string& op, double value) {
  if (op == ">=") return actual >= value || nearly_equal(actual, value);
  if (op == ">") return actual > value && !nearly_equal(actual, value);
  if (op == "<=") return actual <= value || nearly_equal(actual, value);
  if (op == "<") return actual < value && !nearly_equal(actual, value);
  if (op == "==") return nearly_equal(actual, value);
  if (op == "!=") return !nearly_equal(actual, value);
  throw usage_error("unknown comparison '" + op + "' (use >=, >, <=, <, ==, !=)", "op");
}

CriterionResult evaluate_criterion(const std::string& metric, const std::string& op, double value,
                                   const std::string& units,
                                   const std::map<std::string, double>& metrics) {
  if (!is_criterion_op(op))
    throw usage_error(
        "unknown comparison '" + op + "' for metric '" + metric + "' (use >=, >, <=, <, ==, !=)",
        "op");
  CriterionResult result;
  result.metric = metric;
  result.op = op;
  result.value = value;
  result.units = units;
  const auto found = metrics.find(metric);
  if (found != metrics.end()) result.actual = found->second;
  // A NaN compares false with everything but "!=": a metric that could not be computed never
  // passes, whatever the operator.
  result.success =
      result.actual && std::isfinite(*result.actual) && compare(*result.actual, op, value);
  return result;
}

void evaluate_criteria(ScenarioResult& result) {
  for (CriterionResult& criterion : result.criteria)
    criterion = evaluate_criterion(criterion.metric, criterion.op, criterion.value, criterion.units,
                                   result.metrics);
}

std::string describe(const CriterionResult& criterion) {
  const std::string units = criterion.units.empty() ? "" : " " + criterion.units;
  const std::string needs =
      "needs " + criterion.op + " " + detail::format_number(criterion.value) + units;
  const std::string status = criterion.success ? "success" : "failure";
  if (!criterion.actual)
    return criterion.metric + ": not produced by the run (" + needs + "): " + status;
  return criterion.metric + " = " + detail::format_number(*criterion.actual) + units + ", " +
         needs + ": " + status;
}

}  // namespace icub::scenarios
