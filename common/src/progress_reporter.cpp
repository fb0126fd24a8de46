#include "common/progress_reporter.hpp"

#include <algorithm>
#include <chrono>

#include "common/error.hpp"

namespace icub {
namespace {
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressReporter::ProgressReporter(std::uint64_t total, Callback callback, double min_interval_s,
                                   Clock clock)
    : total_(total),
      callback_(std::move(callback)),
      min_interval_s_(min_interval_s),
      clock_(clock ? std::move(clock) : Clock(steady_seconds)),
      start_(clock_()) {
  if (!(min_interval_s >= 0.0)) throw usage_error("must be ≥ 0", "ProgressReporter.min_interval_s");
}

ProgressReport ProgressReporter::report_locked(double now) const {
  ProgressReport r;
  r.done = std::min(total_, produced_ + skipped_);
  r.total = total_;
  r.elapsed_s = std::max(0.0, now - start_);
  r.rate_per_s = produced_ > 0 && r.elapsed_s > 0.0 ? double(produced_) / r.elapsed_s : 0.0;
  r.eta_s =
      r.rate_per_s > 0.0 ? double(total_ - r.done) / r.rate_per_s : (r.done == total_ ? 0.0 : -1.0);
  r.finished = finished_;
  return r;
}

void ProgressReporter::maybe_call_locked(bool force) {
  const double now = clock_();
  if (!force && now - last_call_ < min_interval_s_) return;
  last_call_ = now;
  if (callback_) callback_(report_locked(now));
}

void ProgressReporter::advance(std::uint64_t count) {
  std::lock_guard lock(mutex_);
  produced_ += count;
  maybe_call_locked(false);
}

void ProgressReporter::skip(std::uint64_t count) {
  std::lock_guard lock(mutex_);
  skipped_ += count;
  maybe_call_locked(false);
}

void ProgressReporter::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  maybe_call_locked(true);
}

ProgressReport ProgressReporter::report() const {
  std::lock_guard lock(mutex_);
  return report_locked(clock_());
}

}  // namespace icub
