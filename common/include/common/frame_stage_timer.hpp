// Frame stage timer — where the generator's time goes, per thread, for `icub-twin bench
// generate`: set-up, simulate, render, capture (ground truth and camera effects), detect, crop,
// encode + write, commit. The generator's code marks its stages with FrameStageScope; the marks
// cost nothing (one thread-local test) unless a FrameStageRecording is active on the thread.
//
// A scope attributes the thread's time to its stage until it ends, then returns to the stage
// that was current before (so the render passes inside capture_frame count as render, the rest
// of it as capture). set_next() changes the stage the scope returns to: capture_frame returns to
// "detect", because what a session does after capturing is find the box (the motion detector in
// human mode, the kinematics in robot mode) and steer the gaze.
//
//   FrameStageRecording recording;                       // on this thread, from now on
//   { FrameStageScope scope(FrameStage::render);  render(); }
//   FrameStageTimes times = recording.finish();          // wall and thread-CPU s per stage
//   std::printf("%.1f ms rendering\n", 1e3 * times.wall_s[int(FrameStage::render)]);
//
// Wall time is the figure to read: llvmpipe renders in its own threads, which the thread CPU
// time of the caller does not include.
#pragma once

#include <array>
#include <string_view>

namespace icub {

enum class FrameStage : int {
  other,         // anything not marked (the generator's bookkeeping, the gaps between stages)
  setup,         // creating a session (scene, model, GL context) and a sequence's directories
  simulate,      // physics steps, trajectory, gaze controller
  render,        // GL passes and read-back (RGB, segmentation, depth, occlusion pass)
  capture,       // ground-truth boxes, visible fraction, joints, camera effects
  detect,        // the detected box (motion detector / kinematics) and the gaze's re-targeting
  crop,          // the crop around the detected box
  encode_write,  // PNG/JPEG encoding, atomic file writes, the manifest line
  commit,        // img_info.txt, syncfs, the completion rename
};
inline constexpr int kFrameStageCount = 9;

std::string_view frame_stage_name(FrameStage stage);  // "simulate", "encode_write", ...

struct FrameStageTimes {
  std::array<double, kFrameStageCount> wall_s{};
  std::array<double, kFrameStageCount> thread_cpu_s{};
  double wall(FrameStage s) const { return wall_s[static_cast<int>(s)]; }
  double thread_cpu(FrameStage s) const { return thread_cpu_s[static_cast<int>(s)]; }
  FrameStageTimes& operator+=(const FrameStageTimes& other);
};

// Records this thread's stage times from construction to finish() (or destruction). One at a
// time per thread; a second one on the same thread is an icub::Error.
class FrameStageRecording {
 public:
  FrameStageRecording();
  ~FrameStageRecording();
  FrameStageRecording(const FrameStageRecording&) = delete;
  FrameStageRecording& operator=(const FrameStageRecording&) = delete;
  FrameStageTimes finish();  // stops recording; later calls return the same times

 private:
  bool active_ = true;
  FrameStageTimes times_;
};

class FrameStageScope {
 public:
  explicit FrameStageScope(FrameStage stage);
  ~FrameStageScope();
  FrameStageScope(const FrameStageScope&) = delete;
  FrameStageScope& operator=(const FrameStageScope&) = delete;
  void set_next(FrameStage stage) { previous_ = stage; }  // the stage to return to at the end

 private:
  FrameStage previous_ = FrameStage::other;
};

}  // namespace icub
