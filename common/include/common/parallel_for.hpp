// parallel_for — data parallelism over independent items (images) with std::thread.
//
// Items are handed out one at a time from an atomic counter; each result must be written to its
// own slot (results[i]), so the outcome does not depend on the number of threads or the order in
// which they finish. The first exception thrown by any item is rethrown in the caller after all
// threads stop taking new items.
//
//   parallel_for(images.size(), threads, [&](std::size_t i) { z[i] = pipeline.represent(...); });
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace icub {

// `threads` ≤ 0: one per hardware core.
inline int resolve_thread_count(int threads) {
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

template <typename Function>
void parallel_for(std::size_t count, int threads, Function&& function) {
  const int workers = std::min<int>(resolve_thread_count(threads), static_cast<int>(count));
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) function(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < count && !failed; i = next++) {
      try {
        function(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace icub
