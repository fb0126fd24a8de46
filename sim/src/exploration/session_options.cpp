// The options of the human and robot sessions (sim/exploration/session_options.hpp).
#include "sim/exploration/session_options.hpp"

#include <algorithm>
#include <string>

#include "common/error.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {

void SessionCommon::check(std::string_view owner) const {
  auto bad = [&](const std::string& message, const std::string& field) {
    return usage_error(message, std::string(owner) + "." + field);
  };
  if (object.empty()) throw bad("must name a catalogue object", "object");
  if (!ObjectCatalogue::builtin().contains(object)) {
    try {
      ObjectCatalogue::builtin().get(object);  // the message lists the closest names
    } catch (const Error& e) {
      throw bad(e.message(), "object");
    }
  }
  if (!(duration_s > 0.0 && duration_s <= 3600.0))
    throw bad("must lie in (0, 3600] s", "duration_s");
  if (outputs.width < 16 || outputs.width > 4096)
    throw bad("must lie in [16, 4096]", "outputs.width");
  if (outputs.height < 16 || outputs.height > 4096)
    throw bad("must lie in [16, 4096]", "outputs.height");
  if (!(outputs.frame_rate >= 1.0 && outputs.frame_rate <= 500.0))
    throw bad("must lie in [1, 500] frames per second", "outputs.frame_rate");
  if (outputs.crop_side < 0 || outputs.crop_side > std::min(outputs.width, outputs.height))
    throw bad("must lie in [0, min(width, height)] (0: the default)", "outputs.crop_side");
  try {
    day.check();
  } catch (const Error& e) {
    const std::string field = e.field().value_or("AcquisitionDay");  // "AcquisitionDay.<name>"
    const size_t dot = field.find('.');
    throw bad(e.message(), "day" + (dot == std::string::npos ? "" : field.substr(dot)));
  }
}

void HumanSessionOptions::check() const {
  common.check("HumanSessionOptions");
}

void RobotSessionOptions::check() const {
  common.check("RobotSessionOptions");
  auto bad = [](const std::string& message, const std::string& field) {
    return usage_error(message, "RobotSessionOptions." + field);
  };
  if (!(calibration_error_px >= 0.0 && calibration_error_px <= 100.0))
    throw bad("must lie in [0, 100] px", "calibration_error_px");
  if (hold != RobotHold::physical && hold != RobotHold::weld &&
      hold != RobotHold::physical_then_weld)
    throw bad("unknown hold mode", "hold");
  if (!(slip_tolerance_m > 0.0 && slip_tolerance_m <= 0.2))
    throw bad("must lie in (0, 0.2] m", "slip_tolerance_m");
}

}  // namespace icub::sim
