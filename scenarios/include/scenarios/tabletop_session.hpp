// Table-top session — the paper's second use case (§2.2) in the twin: 3–6 objects stand on the
// table; the robot finds object candidates *in its images* (table-plane segmentation of the
// left eye's depth image, perception/tabletop_candidates.hpp — never the ground-truth
// segmentation, which only fills Candidate::true_object for scoring), looks at
// each, crops it, and acts on a requested one: point, touch, push, grasp. Action success is
// judged physically in the simulation:
//   point — the fingertip ray passes within 3 cm of the target's centre;
//   touch — a contact between the robot's hand and the target;
//   push  — the target moves ≥ 5 cm, every other object < 1 cm;
//   grasp — the target is lifted ≥ 5 cm and held for 2 s.
// Recognition is not done here: the scenario runner names the candidates' crops with its
// pipeline and passes the chosen candidate back.
//
//   TabletopSession table({.scene_path = "", .seed = 1});
//   for (const Candidate& c : table.find_candidates()) {
//     cv::Mat crop = table.look_at(c).crop;         // fixates c, renders, crops around it
//     ...label the crop...
//   }
//   ActionResult r = table.act(Action::push, candidates[2]);   // r.success, r.detail
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "perception/image_box.hpp"
#include "sim/runtime/camera_renderer.hpp"

namespace icub::scenarios {

struct TabletopSessionOptions {
  std::string scene_path;  // empty: the default table-top scene (models/scenes/tabletop.yaml)
  std::uint64_t seed = 1;  // variation of the scene and every other choice
  int width = 320, height = 240;
  int crop_side = 80;  // crop around a candidate (px at 320×240)
  // Scene variation and viewing (tabletop_session.cpp):
  int max_objects = 0;             // > 0: keep only the scene's first N objects (CI-sized table)
  double position_jitter = 0.015;  // seeded jitter of each object's x and y on the table (m)
  double yaw_jitter = 0.3;         // seeded jitter of each object's rotation about z (rad)
  // Gaze points of the overview; candidates seen in several views are merged in 3-D. Empty:
  // one view of the scene's robot.look_at point (or the table centre).
  std::vector<Eigen::Vector3d> overview_points;
  // Grasp fallback, off by default (the physical grasp is the point): after the fingers close,
  // if the hand touches the target, a weld between hand and target (HandController's explicit
  // weld fallback) holds it through the lift; the result's detail says which grasp was used.
  bool grasp_weld = false;
  void check() const;  // throws icub::Error (bad_usage) naming the bad field
};

// An object candidate found in the images.
struct Candidate {
  int id = 0;                                          // index in the last find_candidates()
  perception::ImageBox box;                            // in the overview frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world estimate from depth (m)
  double pixels = 0;                                   // blob area in the overview frame
  // The world box of the blob's depth points (m); `position` is its estimated centre.
  Eigen::AlignedBox3d bounds;
  // For scoring only (never used to find or choose candidates): the scene object whose
  // ground-truth mask overlaps the blob most, "" if none.
  std::string true_object;
};

struct View {
  cv::Mat frame;  // the eye frame after fixating the candidate (BGR)
  cv::Mat crop;   // square crop around the candidate's box in that frame
  perception::ImageBox box;
  double time = 0;  // simulated time when the frame was taken (s)
};

enum class Action { point, touch, push, grasp };
std::string_view action_name(Action action);
Action parse_action(std::string_view name);  // icub::Error (bad_usage) if unknown

struct ActionResult {
  Action action = Action::point;
  bool success = false;
  std::string detail;     // what was measured, e.g. "target moved 6.2 cm, others ≤ 0.3 cm"
  double measured = 0;    // the judged quantity (m or s, see detail)
  double duration_s = 0;  // simulated time the action took
};

class TabletopSession {
 public:
  explicit TabletopSession(const TabletopSessionOptions& options);
  ~TabletopSession();
  TabletopSession(const TabletopSession&) = delete;
  TabletopSession& operator=(const TabletopSession&) = delete;

  // Looks over the table and returns the candidates found in the images, left to right.
  std::vector<Candidate> find_candidates();
  // Fixates the candidate and returns the view with a crop around it.
  View look_at(const Candidate& candidate);
  // Performs the action on the candidate, judges it physically, then returns the arm home.
  ActionResult act(Action action, const Candidate& candidate);
  std::vector<std::string> object_names() const;  // scene objects (for scoring/reports)

  // Rehearsal edits of the table (scenarios/rehearsal.hpp), also script commands. `place` stands
  // a scene object upright with its centre at (x, y) on the table top and lets it settle;
  // `remove` takes it off the table (parked on the floor behind the robot). Both throw
  // icub::Error (bad_usage) for an unknown object or a point off the table. `wait` runs the
  // twin for the given simulated seconds.
  void place(const std::string& object, double x, double y);
  void remove(const std::string& object);
  void wait(double seconds);
  // The table top's extent in the floor plane (m): x from min.x() to max.x(), y likewise.
  Eigen::AlignedBox2d table_extent() const;
  // The live eye images (BGR), each candidate of the last find_candidates() boxed and labelled
  // with `labels[id]` where given, and a free camera's view when `free_camera` is set.
  struct LiveImages {
    cv::Mat left, right, free;
    double time = 0;
  };
  LiveImages live_images(const std::vector<std::string>& labels,
                         const std::optional<sim::LookAtCamera>& free_camera);
  // Called after every simulation step (a live view); it must not change the state.
  void set_step_observer(std::function<void()> observer);
  double time() const;  // simulated seconds
  // The last overview frame (BGR), and a copy with the candidates' blobs, boxes and ids
  // drawn on it (for reports); the table plane's estimated height (m).
  const cv::Mat& overview_frame() const;
  cv::Mat candidates_picture() const;
  double table_height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icub::scenarios
