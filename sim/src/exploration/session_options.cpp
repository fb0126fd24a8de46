// The option checks shared by the human and robot sessions
// (sim/exploration/exploration_session.hpp).
#include <algorithm>
#include <string>

#include "common/error.hpp"
#include "sim/exploration/exploration_session.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {

void check_session_object_and_duration(const std::string& object, double duration_s,
                                       const std::string& owner) {
  auto bad = [&](const std::string& message, const std::string& field) {
    return usage_error(message, owner + "." + field);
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
}

void check_session_outputs_and_day(const SessionOutputs& outputs, const AcquisitionDay& day,
                                   const std::string& owner) {
  auto bad = [&](const std::string& message, const std::string& field) {
    return usage_error(message, owner + "." + field);
  };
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

}  // namespace icub::sim
