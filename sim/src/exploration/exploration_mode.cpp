// Parsing the exploration modes (sim/exploration/exploration_mode.hpp).
#include "sim/exploration/exploration_mode.hpp"

#include "common/error.hpp"

namespace icub::sim {

ExplorationMode parse_exploration_mode(std::string_view text, const std::string& field) {
  try {
    return kExplorationModeNames.parse(text);
  } catch (Error& e) {
    throw e.field(field);
  }
}

}  // namespace icub::sim
