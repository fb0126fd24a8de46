// JUnit XML: one test case per criterion (scenarios/scenario_report.hpp), in the shape CI servers
// (Jenkins, GitLab, GitHub test reporters) read and CARLA's scenario runner writes.
#include <algorithm>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "report/report_format.hpp"
#include "scenarios/scenario_report.hpp"

namespace icub::scenarios {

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
  xml << "  <testsuite name=\"" << detail::xml_escape(suite) << "\" tests=\"" << tests
      << "\" failures=\"" << failures << "\" errors=\"0\" skipped=\"0\">\n";
  xml << "    <properties>\n";
  const auto property = [&](const std::string& name, const std::string& value) {
    xml << "      <property name=\"" << detail::xml_escape(name) << "\" value=\""
        << detail::xml_escape(value) << "\"/>\n";
  };
  property("scenario_file", result.scenario_file);
  property("mode", result.mode);
  property("seed", std::to_string(result.seed));
  property("realtime", result.realtime ? "true" : "false");
  for (const auto& [name, version] : result.versions) property("version." + name, version);
  xml << "    </properties>\n";
  if (result.criteria.empty()) {
    xml << "    <testcase name=\"criteria\" classname=\"" << detail::xml_escape(classname)
        << "\">\n"
        << "      <failure message=\"the scenario defines no criteria\" type=\"no_criteria\"/>\n"
        << "    </testcase>\n";
  }
  for (const CriterionResult& c : result.criteria) {
    const std::string name = c.metric + " " + c.op + " " + detail::format_number(c.value) +
                             (c.units.empty() ? "" : " " + c.units);
    xml << "    <testcase name=\"" << detail::xml_escape(name) << "\" classname=\""
        << detail::xml_escape(classname) << "\"";
    if (c.success) {
      xml << "/>\n";
      continue;
    }
    const std::string message = describe(c);
    xml << ">\n      <failure message=\"" << detail::xml_escape(message) << "\" type=\""
        << (c.actual ? "threshold" : "missing_metric") << "\">" << detail::xml_escape(message)
        << "</failure>\n    </testcase>\n";
  }
  xml << "  </testsuite>\n</testsuites>\n";
  return xml.str();
}

void write_junit(const ScenarioResult& result, const std::filesystem::path& file) {
  if (file.empty()) throw usage_error("the JUnit file name is empty", "junit_file");
  icub::write_file_atomically(file, junit_xml(result));
}

}  // namespace icub::scenarios
