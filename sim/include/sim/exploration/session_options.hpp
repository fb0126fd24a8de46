// Options of the human-mode and robot-mode exploration sessions
// (sim/exploration/exploration_session.hpp): what both share (SessionCommon), then each mode's own.
//
//   const SessionCommon common{.object = "mug_1", .seed = 3, .duration_s = 10.0};
//   auto human = make_human_session({.common = common});
//   auto robot = make_robot_session({.common = common, .calibration_error_px = 2.0});
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "sim/control/trajectory.hpp"
#include "sim/exploration/acquisition_day.hpp"
#include "sim/exploration/frame.hpp"

namespace icub::sim {

// The fields every exploration session has.
struct SessionCommon {
  std::string scene_path{};  // empty: the default table-top scene (robot mode removes its objects)
  std::string object{};      // catalogue name of the object shown (human) or handed over (robot)
  std::uint64_t seed = 1;    // the trajectory or waypoints and every other per-session choice
  AcquisitionDay day{};
  double duration_s = 20.0;  // simulated length of the session
  SessionOutputs outputs{};
  // A catalogue object, a duration in (0, 3600] s, the outputs (image size, frame rate, crop
  // side) and the day. Errors are bad_usage and name "<owner>.object", "<owner>.duration_s",
  // "<owner>.outputs.<field>" or "<owner>.day.<field>".
  void check(std::string_view owner) const;
};

struct HumanSessionOptions {
  SessionCommon common{};
  // Transformations preset: the object follows this iCubWorld Transformations sequence in front
  // of the eyes (make_transformation_trajectory) instead of a random human trajectory.
  std::optional<Transformation> transformation{};
  // depth: the gaze and the box follow the closest blob of the two eyes' disparity map
  // (perception/disparity_blobber.hpp); the right eye is rendered every frame.
  TrackingCue cue = TrackingCue::motion;
  void check() const;  // throws icub::Error (bad_usage) naming the bad field
};

// How the robot's right hand keeps the object it is handed (sim/control/hand_controller.hpp).
enum class RobotHold {
  physical,  // the fingers close on the object and friction alone holds it (it may slip or fall)
  weld,      // the fingers close, and a weld equality holds the object where it was handed over
  // physical, and the weld catches the object when the fingers do not hold it after the
  // hand-over or it slips more than slip_tolerance_m in the hand (sim/exploration/robot_session.hpp
  // reports whether and when)
  physical_then_weld,
};

struct RobotSessionOptions {
  SessionCommon common{};
  double calibration_error_px = 0.0;  // std-dev of a fixed per-session offset of the FK box
  RobotHold hold = RobotHold::physical_then_weld;
  double slip_tolerance_m = 0.01;  // physical_then_weld: slip of the object centre in the hand
  void check() const;              // throws icub::Error (bad_usage) naming the bad field
};

}  // namespace icub::sim
