#include "common/line_socket.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <optional>

namespace icub {
namespace {

using Clock = std::chrono::steady_clock;

// poll() on one descriptor for reading until `deadline` (none: as long as it takes), restarted
// after signals.
bool wait_readable(int fd, std::optional<Clock::time_point> deadline) {
  for (;;) {
    int wait_ms = -1;
    if (deadline) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      wait_ms = left > 0 ? static_cast<int>(left) : 0;
    }
    pollfd ready{fd, POLLIN, 0};
    const int polled = ::poll(&ready, 1, wait_ms);
    if (polled < 0 && errno == EINTR) continue;
    return polled > 0;
  }
}

}  // namespace

bool LineSocket::send_line(const std::string& line) {
  const std::string text = line + "\n";
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = ::send(fd_, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

LineSocket::ReadStatus LineSocket::read_line(std::string& line, int timeout_ms,
                                             std::size_t max_bytes) {
  std::optional<Clock::time_point> deadline;
  if (timeout_ms >= 0) deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto end = buffer_.find('\n');
    if (end != std::string::npos) {
      line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      return ReadStatus::line;
    }
    if (buffer_.size() > max_bytes) return ReadStatus::too_long;
    if (closed_) return ReadStatus::closed;
    if (!wait_readable(fd_, deadline)) return ReadStatus::timeout;
    char chunk[65536];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      closed_ = true;  // the end of the stream, or the peer is gone
      continue;
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

bool LineSocket::readable_now() {
  return closed_ || !buffer_.empty() || wait_readable(fd_, Clock::now());
}

}  // namespace icub
