// Exploration sessions — the twin acting out the paper's two on-the-fly acquisition modes (§2.2)
// one frame at a time, for the dataset generator (`icub-twin generate`) and the
// scenario runner (`icub-twin run`):
//  - human mode: a demonstrator's hand and forearm hold a catalogue object and move it along a
//    smooth random trajectory in front of the robot; the robot's gaze tracks the *motion
//    detector's* box (perception/motion_detector.hpp), never the ground truth; the crop is taken
//    around the detected box (80×80 at 320×240);
//  - robot mode: the object is held in the robot's hand; the arm explores random waypoints
//    (sim/control/trajectory.hpp) while the gaze tracks the hand; the box comes from projecting the
//    held object through the forward kinematics (optionally with a calibration error); the hand may
//    occlude the object (visible fraction recorded); the crop is 160×160 at 320×240.
// An acquisition *day* fixes one variation setting (lighting, background, clutter, object look,
// camera noise/blur/exposure), as in iCubWorld: same day seed → same look.
//
//   HumanSessionOptions options;  options.object = "mug_1";  options.seed = 3;
//   std::unique_ptr<ExplorationSession> session = make_human_session(options);
//   while (!session->done()) { Frame f = session->next_frame(); use(f.crop, f.box_detected); }
//
// Every random choice comes from the options' seeds: the same options give the same frames
// (pixels included) on one machine.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "perception/image_box.hpp"
#include "sim/control/trajectory.hpp"
#include "sim/model/scene_spec.hpp"

namespace icub::sim {

// One acquisition day: the variation setting shared by every sequence of that day.
struct AcquisitionDay {
  int index = 1;                         // day number (1-based), stored in the manifest
  std::uint64_t seed = 1;                // seeds every choice below that is not given explicitly
  double light_intensity_jitter = 0.25;  // relative, ±
  double light_colour_jitter = 0.08;     // per channel, ±
  double light_direction_jitter = 0.4;   // rad, ±
  double background_colour_jitter = 0.15;
  int clutter_objects = 2;          // structured clutter on the table behind the scene
  bool object_day_look = true;      // objects get the day's texture variation (object_fragment.hpp)
  double camera_noise_sigma = 2.0;  // grey levels, Gaussian sensor noise (0: none)
  double camera_blur_sigma = 0.0;   // px (0: none)
  double exposure_gain_jitter = 0.1;  // relative, ±
  void check() const;
};

// Applies the day's scene variations (lights, colours, clutter, object look) to a scene spec.
SceneSpec apply_day(SceneSpec scene, const AcquisitionDay& day);
// Applies the day's camera effects (exposure, blur, noise) to a BGR frame, seeded per frame.
void apply_camera_effects(cv::Mat& bgr, const AcquisitionDay& day, std::uint64_t frame_seed);

// One captured eye frame with its ground truth.
struct Frame {
  int index = 0;                   // frame number in the session, from 0
  double t = 0.0;                  // simulated seconds since the session started
  std::string mode;                // "human" | "robot"
  std::string object;              // catalogue name of the object shown
  std::string category, instance;  // from the catalogue
  cv::Mat rgb;                     // CV_8UC3 BGR, left eye, after camera effects
  cv::Mat right_rgb;               // right eye, only with SessionOutputs::right_eye
  cv::Mat depth;                   // CV_32F metres, empty unless requested
  cv::Mat segmentation;            // CV_32S catalogue ids, empty unless requested
  std::optional<perception::ImageBox> box_detected;  // human: motion detector; robot: FK projection
  std::optional<perception::ImageBox>
      box_true;                          // from the segmentation of the object; none if unseen
  double iou = 0.0;                      // of the two boxes (0 if either is missing)
  double visible_fraction = 0.0;         // visible object pixels / object pixels without occluders
  cv::Point2d object_centre_px{-1, -1};  // projection of the object's centre (robot-mode check)
  cv::Mat crop;                          // square crop around box_detected; empty if none
  std::map<std::string, double> joints;  // robot joint positions by official name (rad)
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();  // OpenCV axes
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
};

struct SessionOutputs {
  int width = 320, height = 240;  // eye image size
  int crop_side = 0;              // 0: the real app's default for the mode (image_crop.hpp)
  double frame_rate = 20.0;       // frames per simulated second
  bool depth = false, segmentation_image = false;  // keep these images in the Frame
  bool right_eye = false;  // also render the right eye into Frame::right_rgb (transformations)
};

// The checks both sessions share: a catalogue object, a duration in (0, 3600] s, the outputs
// (image size, frame rate, crop side) and the day. Errors are bad_usage and name
// "<owner>.object", "<owner>.duration_s", "<owner>.outputs.<field>" or "<owner>.day.<field>".
void check_session_object_and_duration(const std::string& object, double duration_s,
                                       const std::string& owner);
void check_session_outputs_and_day(const SessionOutputs& outputs, const AcquisitionDay& day,
                                   const std::string& owner);

struct HumanSessionOptions {
  std::string scene_path;  // empty: the default table-top scene
  std::string object;      // catalogue name of the object the demonstrator holds
  std::uint64_t seed = 1;  // trajectory and every other per-session choice
  AcquisitionDay day;
  double duration_s = 20.0;  // simulated length of the session
  // Transformations preset: the object follows this iCubWorld Transformations sequence in front
  // of the eyes (make_transformation_trajectory) instead of a random human trajectory.
  std::optional<Transformation> transformation;
  SessionOutputs outputs;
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
  std::string scene_path;  // empty: the default table-top scene (its own objects are removed)
  std::string object;      // catalogue name of the object handed to the robot's right hand
  std::uint64_t seed = 1;  // exploration waypoints and the calibration error
  AcquisitionDay day;
  double duration_s = 20.0;
  double calibration_error_px = 0.0;  // std-dev of a fixed per-session offset of the FK box
  RobotHold hold = RobotHold::physical_then_weld;
  double slip_tolerance_m = 0.01;  // physical_then_weld: slip of the object centre in the hand
  SessionOutputs outputs;
  void check() const;
};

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
