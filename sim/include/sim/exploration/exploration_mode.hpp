// The two on-the-fly acquisition modes of an exploration session, and their one spelling
// ("human", "robot") in manifests, reports, folder names and command lines.
#pragma once

#include <string>
#include <string_view>

namespace icub::sim {

enum class ExplorationMode {
  human,  // a demonstrator holds the object and moves it in front of the robot
  robot,  // the object is in the robot's hand and the arm explores
};

std::string to_string(ExplorationMode mode);  // "human" | "robot"
// The inverse of to_string; anything else is an icub::Error (bad_usage) naming `field`.
ExplorationMode parse_exploration_mode(std::string_view text, const std::string& field = "mode");

}  // namespace icub::sim
