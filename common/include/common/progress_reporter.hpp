// ProgressReporter — rate and ETA of a long run (the generator's progress bar), as a
// callback: the library never prints; the command line renders the reports.
//
// advance(n) counts frames produced; skip(n) counts frames already on disk (a resumed run), which
// count towards "done" but not towards the rate. The callback is called at most once per
// `min_interval_s` (and always by finish()), under a lock, so advance() may be called from
// several jobs at once.
//
//   ProgressReporter progress(total, [](const ProgressReport& r) {
//     std::fprintf(stderr, "\r%llu/%llu  %.1f frames/s  ETA %.0f s", ...);
//   });
//   progress.advance();  ...  progress.finish();
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>

namespace icub {

struct ProgressReport {
  std::uint64_t done = 0;  // produced + skipped
  std::uint64_t total = 0;
  double elapsed_s = 0.0;
  double rate_per_s = 0.0;  // produced / elapsed (0 until something was produced)
  double eta_s = -1.0;      // remaining / rate; −1 while unknown
  bool finished = false;
};

class ProgressReporter {
 public:
  using Callback = std::function<void(const ProgressReport&)>;
  using Clock = std::function<double()>;  // monotonic seconds; default std::chrono::steady_clock

  ProgressReporter(std::uint64_t total, Callback callback, double min_interval_s = 0.5,
                   Clock clock = {});

  void advance(std::uint64_t count = 1);
  void skip(std::uint64_t count);
  void finish();  // a final report with finished = true (once)
  ProgressReport report() const;

 private:
  ProgressReport report_locked(double now) const;
  void maybe_call_locked(bool force);

  std::uint64_t total_;
  Callback callback_;
  double min_interval_s_;
  Clock clock_;
  double start_;
  double last_call_ = -1e300;
  std::uint64_t produced_ = 0, skipped_ = 0;
  bool finished_ = false;
  mutable std::mutex mutex_;
};

}  // namespace icub
