// The scenario file reader, and the report's JSON of what it read (report.json).
#include "common/error.hpp"
#include "fuzz_input.hpp"
#include "scenarios/scenario_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Relative scene paths resolve as for the shipped scenarios, so the seeds' scenes are found.
  static const std::string dir = icub::scenarios::shipped_scenarios_directory();
  try {
    const auto spec =
        icub::scenarios::parse_scenario_spec(icub::fuzz::as_text(data, size), "fuzz.yaml", dir);
    icub::scenarios::to_json(spec).dump();
  } catch (const icub::Error&) {
  }
  return 0;
}
