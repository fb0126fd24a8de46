// The work of a generation run, shared by dataset_generator.cpp (worker threads) and
// generator_worker_processes.cpp (worker processes): the queue of sequences the workers take
// from, the production of one sequence, and the parent's side of one worker process.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "common/frame_stage_timer.hpp"
#include "common/progress_reporter.hpp"
#include "datasets/dataset_generator.hpp"

namespace icub::datasets {

// Shared state of the workers: the queue of sequences, the first error, the stop flag, and
// what the workers produced.
class WorkQueue {
 public:
  explicit WorkQueue(std::vector<const PlannedSequence*> todo) : todo_(std::move(todo)) {}

  const PlannedSequence* next() {
    if (stopped()) return nullptr;
    const std::size_t i = next_.fetch_add(1);
    return i < todo_.size() ? todo_[i] : nullptr;
  }
  bool stopped() const { return stop_.load(std::memory_order_relaxed); }
  void fail(std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::move(error);
    stop_ = true;
  }
  void rethrow_if_failed() {
    if (error_) std::rethrow_exception(error_);
  }
  std::size_t size() const { return todo_.size(); }
  void count_generated() { ++generated_; }
  std::size_t generated() const { return generated_; }
  void count_frame() { ++frames_; }
  std::uint64_t frames() const { return frames_; }
  void add_stage_times(const FrameStageTimes& times) {
    std::lock_guard lock(mutex_);
    stage_times_ += times;
  }
  FrameStageTimes stage_times() {
    std::lock_guard lock(mutex_);
    return stage_times_;
  }
  // Worker processes: CPU seconds and peak resident size of each, once it has exited.
  void add_worker_usage(double cpu_s, double peak_rss_mb) {
    std::lock_guard lock(mutex_);
    worker_cpu_s_ += cpu_s;
    worker_peak_rss_mb_ += peak_rss_mb;
  }
  double worker_cpu_s() {
    std::lock_guard lock(mutex_);
    return worker_cpu_s_;
  }
  double worker_peak_rss_mb() {
    std::lock_guard lock(mutex_);
    return worker_peak_rss_mb_;
  }

 private:
  std::vector<const PlannedSequence*> todo_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> generated_{0};
  std::atomic<std::uint64_t> frames_{0};
  std::mutex mutex_;
  std::exception_ptr error_;
  FrameStageTimes stage_times_;
  double worker_cpu_s_ = 0.0, worker_peak_rss_mb_ = 0.0;
};

// What a sequence's producer asks of whoever runs it: whether to stop (the sequence is then
// left partial) and where each written frame is counted.
struct SequenceControl {
  std::function<bool()> stopped;
  std::function<void()> frame_written;
};

// Produces one sequence into options.out; returns false if told to stop meanwhile. Errors are
// icub::Error naming the sequence.
bool generate_sequence(const GeneratorOptions& options, const PlannedSequence& sequence,
                       const SessionFactory& factory, const SequenceControl& control);

// The parent's side of one worker process (options.worker_command): starts it, hands it
// sequences from the queue until the queue is empty or stopped, counts its frames into the
// queue and `progress`, and records its failure (or its death) in the queue.
void run_worker_process(const GeneratorOptions& options, WorkQueue& queue,
                        ProgressReporter& progress);

}  // namespace icub::datasets
