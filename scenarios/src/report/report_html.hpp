// report.html — the human-readable report for browsers (CI artefact viewers show HTML, not
// Markdown): the same sections as report.md. Written as XHTML-compatible HTML5 (every element
// closed, the five XML escapes), so that it can also be checked with an XML parser.
//
//   std::string html = detail::report_html(result, {{"pictures/timeline.png", "Timeline"}});
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scenarios/scenario_result.hpp"

namespace icub::scenarios::detail {

// `pictures`: (file relative to the report directory, caption), in the order shown.
std::string report_html(const ScenarioResult& result,
                        const std::vector<std::pair<std::string, std::string>>& pictures);

}  // namespace icub::scenarios::detail
