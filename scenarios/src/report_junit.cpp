// JUnit XML: one test case per criterion (scenarios/scenario_report.hpp), in the shape CI servers
// (Jenkins, GitLab, GitHub test reporters) read and CARLA's scenario runner writes.
#include <algorithm>
#include <sstream>

#include "common/error.hpp"
#include "report_format.hpp"
#include "scenarios/scenario_report.hpp"
#include "sim/atomic_file.hpp"

namespace icub::scenarios {
namespace {

// Escapes the five XML specials; drops the control characters XML 1.0 forbids (all below 0x20
// except tab, newline and carriage return). UTF-8 bytes ≥ 0x80 pass through unchanged.
std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') break;
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string junit_xml(const ScenarioResult& result) {
  const std::string suite = result.name.empty() ? "scenario" : result.name;
  const std::string classname = "icub-twin." + suite;
  const std::size_t tests = std::max<std::size_t>(1, result.criteria.size());
  const std::size_t failures =
      result.criteria.empty()
          ? 1
          : static_cast<std::size_t>(std::count_if(result.criteria.begin(), result.criteria.end(),
                                                   [](const auto& c) { return !c.success; }));
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml << "<testsuites name=\"icub-twin run\" tests=\"" << tests << "\" failures=\"" << failures
      << "\" errors=\"0\">\n";
  xml << "  <testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << tests << "\" failures=\""
      << failures << "\" errors=\"0\" skipped=\"0\">\n";
  xml << "    <properties>\n";
  const auto property = [&](const std::string& name, const std::string& value) {
    xml << "      <property name=\"" << xml_escape(name) << "\" value=\"" << xml_escape(value)
        << "\"/>\n";
  };
  property("scenario_file", result.scenario_file);
  property("mode", result.mode);
  property("seed", std::to_string(result.seed));
  property("realtime", result.realtime ? "true" : "false");
  for (const auto& [name, version] : result.versions) property("version." + name, version);
  xml << "    </properties>\n";
  if (result.criteria.empty()) {
    xml << "    <testcase name=\"criteria\" classname=\"" << xml_escape(classname) << "\">\n"
        << "      <failure message=\"the scenario defines no criteria\" type=\"no_criteria\"/>\n"
        << "    </testcase>\n";
  }
  for (const CriterionResult& c : result.criteria) {
    const std::string name = c.metric + " " + c.op + " " + detail::format_number(c.value) +
                             (c.units.empty() ? "" : " " + c.units);
    xml << "    <testcase name=\"" << xml_escape(name) << "\" classname=\"" << xml_escape(classname)
        << "\"";
    if (c.success) {
      xml << "/>\n";
      continue;
    }
    const std::string message = describe(c);
    xml << ">\n      <failure message=\"" << xml_escape(message) << "\" type=\""
        << (c.actual ? "threshold" : "missing_metric") << "\">" << xml_escape(message)
        << "</failure>\n    </testcase>\n";
  }
  xml << "  </testsuite>\n</testsuites>\n";
  return xml.str();
}

void write_junit(const ScenarioResult& result, const std::filesystem::path& file) {
  if (file.empty()) throw usage_error("the JUnit file name is empty", "--junit");
  sim::write_file_atomically(file, junit_xml(result));
}

}  // namespace icub::scenarios
