// The two on-the-fly acquisition modes of an exploration session, and their one spelling
// ("human", "robot") in manifests, reports, folder names and command lines; and the two cues a
// human-mode session can track the object by ("motion", "depth").
#pragma once

#include <string>
#include <string_view>

#include "common/enum_names.hpp"

namespace icub::sim {

enum class ExplorationMode {
  human,  // a demonstrator holds the object and moves it in front of the robot
  robot,  // the object is in the robot's hand and the arm explores
};
inline constexpr auto kExplorationModeNames = enum_names<ExplorationMode>(
    "exploration mode", {{ExplorationMode::human, "human"}, {ExplorationMode::robot, "robot"}});

inline std::string to_string(ExplorationMode mode) {  // "human" | "robot"
  return kExplorationModeNames.print(mode);
}
// The inverse of to_string; anything else is an icub::Error (bad_usage) naming `field`.
ExplorationMode parse_exploration_mode(std::string_view text, const std::string& field = "mode");

// What finds the object in human mode: the independent-motion detector (the paper's acquisitions)
// or the closest blob in the eyes' disparity map (as the iCubWorld Transformations acquisition
// did, so that an object turning in place or held still is still found).
enum class TrackingCue { motion, depth };
inline constexpr auto kTrackingCueNames = enum_names<TrackingCue>(
    "tracking cue", {{TrackingCue::motion, "motion"}, {TrackingCue::depth, "depth"}});

}  // namespace icub::sim
