// Lines over a stream socket, for the line protocols between the twin and its child processes
// (child_process.hpp on the parent's side; a worker's own side reads its end the same way).
// Sending never raises SIGPIPE: a peer that has gone is `false` from send_line.
//
//   LineSocket socket(fd);
//   socket.send_line("hello");
//   std::string line;
//   if (socket.read_line(line, 1000, 1 << 20) == LineSocket::ReadStatus::line) use(line);
#pragma once

#include <cstddef>
#include <string>

namespace icub {

class LineSocket {
 public:
  explicit LineSocket(int fd) : fd_(fd) {}  // does not own fd

  // Sends one line (a newline is added); false when the peer no longer reads.
  bool send_line(const std::string& line);

  enum class ReadStatus { line, timeout, closed, too_long };
  // Waits at most `timeout_ms` (-1: as long as it takes) for the next line, without its
  // newline, into `line`; too_long once more than `max_bytes` arrived without a newline.
  ReadStatus read_line(std::string& line, int timeout_ms, std::size_t max_bytes);

  // Whether the peer has sent something or closed its side, without waiting.
  bool readable_now();

 private:
  int fd_;
  std::string buffer_;  // bytes read past the last line
  bool closed_ = false;
};

}  // namespace icub
