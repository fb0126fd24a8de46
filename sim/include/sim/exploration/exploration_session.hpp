// Exploration sessions — the twin acting out the paper's two on-the-fly acquisition modes (§2.2)
// one frame at a time, for the dataset generator (`icub-twin generate`) and the
// scenario runner (`icub-twin run`):
//  - human mode: a demonstrator's hand and forearm hold a catalogue object and move it along a
//    smooth random trajectory in front of the robot; the robot's gaze tracks the *motion
//    detector's* box (perception/motion_detector.hpp), or with TrackingCue::depth the closest
//    blob of the two eyes (perception/disparity_blobber.hpp), never the ground truth; the crop
//    is taken around the detected box (80×80 at 320×240);
//  - robot mode: the object is held in the robot's hand; the arm explores random waypoints
//    (sim/control/trajectory.hpp) while the gaze tracks the hand; the box is a square around the
//    hand projected through the forward kinematics (optionally with a calibration error); the hand
//    may occlude the object (visible fraction recorded); the crop is 160×160 at 320×240.
// An acquisition *day* (sim/exploration/acquisition_day.hpp) fixes one variation setting, as in
// iCubWorld: same day seed → same look. Frames: sim/exploration/frame.hpp; options:
// sim/exploration/session_options.hpp.
//
//   HumanSessionOptions options;  options.common.object = "mug_1";  options.common.seed = 3;
//   std::unique_ptr<ExplorationSession> session = make_human_session(options);
//   while (!session->done()) { Frame f = session->next_frame(); use(f.crop, f.box_detected); }
//
// Every random choice comes from the options' seeds: the same options give the same frames
// (pixels included) on one machine.
#pragma once

#include <memory>

#include "sim/exploration/frame.hpp"
#include "sim/exploration/session_options.hpp"

namespace icub::sim {

class ExplorationSession {
 public:
  virtual ~ExplorationSession() = default;
  virtual bool done() const = 0;   // true once duration_s is reached
  virtual Frame next_frame() = 0;  // advances the simulation by 1/frame_rate and captures
  virtual int frames_total() const = 0;
};

std::unique_ptr<ExplorationSession> make_human_session(const HumanSessionOptions& options);
std::unique_ptr<ExplorationSession> make_robot_session(const RobotSessionOptions& options);

}  // namespace icub::sim
