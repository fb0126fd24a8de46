// Robot-mode exploration session (paper §2.2) — what make_robot_session returns, with
// the grasp's own report (sim/exploration/exploration_session.hpp has the common interface).
//
// The session:
//  1. builds the scene (the default table-top, or options.scene_path) without its own objects,
//     with the day's variation (apply_day) and the catalogue object to be handed over; clutter
//     standing under the hand's exploration box is moved to the far half of the table;
//  2. hand-over: the right arm is put in a receiving posture (palm facing the body's mid-plane,
//     fingers forward), the object is held against the palm (its smallest extent across the
//     palm, its largest along the fingers' wrapping axis, its centre 3 cm towards the wrist) as a
//     person would hold it out — turned, slanted and slid along its length as the seed's
//     hand-over has it — the hand closes on it (HandController::grasp), and the person lets go;
//     with RobotHold::physical_then_weld a weld takes over if the fingers do not hold it
//     (RobotSessionOptions::hold);
//  3. exploration: the arm reaches random waypoints with random wrist rotations
//     (make_exploration_targets, a 8×14×12 cm box 24–32 cm in front of the waist, right of
//     the mid-plane, 12–24 cm above it), each along a minimum-jerk path lasting until the next
//     waypoint; the gaze re-targets the held object every 0.2 s as the kinematics place it;
//  4. frames (sim/exploration/frame_capture.hpp): box_detected is the crop square around the
//     hand's projection (sim/exploration/hand_crop_box.hpp, plus the per-session calibration
//     offset), box_true comes from the segmentation, and visible_fraction counts the object
//     pixels that the robot hides (a segmentation pass with the robot not drawn).
// Frame 0 is captured at session time 0 (right after the hand-over); each next_frame advances
// 1/frame_rate.
//
//   RobotSessionOptions options;  options.object = "car_1";  options.seed = 4;
//   RobotSession session(options);
//   while (!session.done()) { Frame f = session.next_frame(); use(f.crop, f.box_detected); }
//   if (session.grasp_report().weld_engaged) ...   // the fingers alone did not keep it
#pragma once

#include <memory>
#include <optional>

#include "sim/exploration/exploration_session.hpp"
#include "sim/runtime/world.hpp"

namespace icub::sim {

struct RobotGraspReport {
  bool fingers_held_at_handover = false;  // the hand held the object once the person let go
  bool weld_engaged = false;              // a weld holds the object (RobotHold)
  std::optional<double> weld_engaged_t;   // session time it took over (0: at the hand-over)
  double max_slip_m = 0.0;  // largest distance of the object centre from its grasp place in
                            // the hand, over the frames so far
};

class RobotSession final : public ExplorationSession {
 public:
  explicit RobotSession(const RobotSessionOptions& options);  // checks the options
  ~RobotSession() override;

  bool done() const override;
  Frame next_frame() override;
  int frames_total() const override;

  const RobotGraspReport& grasp_report() const;
  const World& world() const;
  // The scene name of the held object in world() ("held").
  static constexpr const char* held_object_name = "held";

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace icub::sim
