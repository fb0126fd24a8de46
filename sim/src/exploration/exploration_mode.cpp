// The spelling of the exploration modes (sim/exploration/exploration_mode.hpp).
#include "sim/exploration/exploration_mode.hpp"

#include "common/error.hpp"

namespace icub::sim {

std::string to_string(ExplorationMode mode) {
  switch (mode) {
    case ExplorationMode::human:
      return "human";
    case ExplorationMode::robot:
      return "robot";
  }
  throw Error("unknown exploration mode " + std::to_string(static_cast<int>(mode)))
      .field("ExplorationMode");
}

ExplorationMode parse_exploration_mode(std::string_view text, const std::string& field) {
  for (ExplorationMode mode : {ExplorationMode::human, ExplorationMode::robot})
    if (to_string(mode) == text) return mode;
  throw usage_error("expected human or robot, got '" + std::string(text) + "'", field);
}

}  // namespace icub::sim
