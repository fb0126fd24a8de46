// report.html (report_html.hpp).
#include "report/report_html.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "report/report_format.hpp"

namespace icub::scenarios::detail {

std::string report_html(const ScenarioResult& result,
                        const std::vector<std::pair<std::string, std::string>>& pictures) {
  std::ostringstream h;
  const bool success = result.success();
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n"
    << "<title>Scenario report: " << xml_escape(result.name) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1040px;margin:1em auto;padding:0 1em}"
       "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;"
       "padding:2px 8px;text-align:left}.success{color:#070}.failure{color:#b00}"
       "img{max-width:100%;border:1px solid #ddd}figure{margin:1em 0}</style>\n"
    << "</head>\n<body>\n";
  h << "<h1>Scenario report: " << xml_escape(result.name) << "</h1>\n";
  const auto met = std::count_if(result.criteria.begin(), result.criteria.end(),
                                 [](const auto& c) { return c.success; });
  h << "<p class=\"" << (success ? "success" : "failure") << "\"><b>"
    << (success ? "SUCCESS" : "FAILURE") << "</b> — " << met << " of " << result.criteria.size()
    << " criteria met</p>\n";
  h << "<table>\n";
  const auto row = [&](const std::string& key, const std::string& value) {
    h << "<tr><th>" << xml_escape(key) << "</th><td>" << xml_escape(value) << "</td></tr>\n";
  };
  row("scenario file", result.scenario_file);
  row("mode", result.mode);
  row("seed", std::to_string(result.seed));
  row("timing", result.realtime ? "real time (slow frames dropped)" : "lockstep");
  for (const auto& [name, version] : result.versions) row(name, version);
  h << "</table>\n<h2>Criteria</h2>\n";
  if (result.criteria.empty()) {
    h << "<p class=\"failure\">The scenario defines no criteria (counts as a failure).</p>\n";
  } else {
    h << "<table>\n<tr><th>metric</th><th>needs</th><th>actual</th><th>status</th></tr>\n";
    for (const CriterionResult& c : result.criteria) {
      const std::string units = c.units.empty() ? "" : " " + c.units;
      h << "<tr><td>" << xml_escape(c.metric) << "</td><td>"
        << xml_escape(c.op + " " + format_number(c.value) + units) << "</td><td>"
        << xml_escape(c.actual ? format_number(*c.actual) + units : "not produced")
        << "</td><td class=\"" << (c.success ? "success\">success" : "failure\">failure")
        << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  h << "<h2>Metrics</h2>\n<table>\n";
  for (const auto& [name, value] : result.metrics) row(name, format_number(value));
  h << "</table>\n";
  if (!result.stage_latency_ms.empty()) {
    h << "<h2>Compute latency per frame (ms)</h2>\n<table>\n";
    for (const auto& [stage, ms] : result.stage_latency_ms) row(stage, format_number(ms));
    h << "</table>\n";
  }
  if (!pictures.empty()) {
    h << "<h2>Pictures</h2>\n";
    for (const auto& [file, caption] : pictures)
      h << "<figure><img src=\"" << xml_escape(file) << "\" alt=\"" << xml_escape(caption)
        << "\"/><figcaption>" << xml_escape(caption) << "</figcaption></figure>\n";
  }
  if (!result.timeline.empty()) {
    h << "<h2>Timeline</h2>\n<table>\n<tr><th>t (s)</th><th>kind</th><th>event</th></tr>\n";
    for (const TimelineEvent& e : result.timeline) {
      char t[32];
      std::snprintf(t, sizeof(t), "%.2f", e.t);
      h << "<tr><td>" << t << "</td><td>" << xml_escape(e.kind) << "</td><td>" << xml_escape(e.text)
        << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace icub::scenarios::detail
