#include "common/frame_stage_timer.hpp"

#include <chrono>
#include <ctime>

#include "common/error.hpp"

namespace icub {
namespace {

struct ThreadStages {
  FrameStageTimes* times = nullptr;  // null: not recording
  FrameStage current = FrameStage::other;
  double wall_since = 0.0, cpu_since = 0.0;
};
thread_local ThreadStages stages;

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double thread_cpu_now() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Charges the time since the last switch to the current stage, then makes `next` current.
FrameStage switch_to(FrameStage next) {
  ThreadStages& s = stages;
  const FrameStage previous = s.current;
  if (s.times != nullptr) {
    const double wall = wall_now(), cpu = thread_cpu_now();
    s.times->wall_s[static_cast<int>(previous)] += wall - s.wall_since;
    s.times->thread_cpu_s[static_cast<int>(previous)] += cpu - s.cpu_since;
    s.wall_since = wall;
    s.cpu_since = cpu;
  }
  s.current = next;
  return previous;
}

}  // namespace

std::string_view frame_stage_name(FrameStage stage) {
  switch (stage) {
    case FrameStage::other:
      return "other";
    case FrameStage::setup:
      return "setup";
    case FrameStage::simulate:
      return "simulate";
    case FrameStage::render:
      return "render";
    case FrameStage::capture:
      return "capture";
    case FrameStage::detect:
      return "detect";
    case FrameStage::crop:
      return "crop";
    case FrameStage::encode_write:
      return "encode_write";
    case FrameStage::commit:
      return "commit";
  }
  return "unknown";
}

FrameStageTimes& FrameStageTimes::operator+=(const FrameStageTimes& other) {
  for (int i = 0; i < kFrameStageCount; ++i) {
    wall_s[i] += other.wall_s[i];
    thread_cpu_s[i] += other.thread_cpu_s[i];
  }
  return *this;
}

FrameStageRecording::FrameStageRecording() {
  if (stages.times != nullptr)
    throw Error("a frame stage recording is already active on this thread")
        .field("FrameStageRecording");
  stages.times = &times_;
  stages.current = FrameStage::other;
  stages.wall_since = wall_now();
  stages.cpu_since = thread_cpu_now();
}

FrameStageRecording::~FrameStageRecording() {
  finish();
}

FrameStageTimes FrameStageRecording::finish() {
  if (active_) {
    switch_to(FrameStage::other);  // charges the last stretch
    stages.times = nullptr;
    active_ = false;
  }
  return times_;
}

FrameStageScope::FrameStageScope(FrameStage stage) : previous_(switch_to(stage)) {}

FrameStageScope::~FrameStageScope() {
  switch_to(previous_);
}

}  // namespace icub
