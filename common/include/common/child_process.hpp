// A child process the twin talks to in lines over one Unix socket (line_socket.hpp: a dead child
// is then an error on send, never a SIGPIPE). The socket is the child's stdin and stdout, or
// one descriptor of its choosing (its stdout then goes to our stderr, so that stray prints never
// mix with the protocol). Its stderr goes to a file whose last line errors quote, or stays ours;
// it leads its own process group, so that ending it ends whatever it started.
//
//   ChildProcess child({"python3", "recognizer.py"}, {.stderr_file = folder / "stderr.log"});
//   child.send_line("{\"id\": 1, ...}");
//   std::string reply;
//   if (child.read_line(reply, 5000, 1 << 20) != ChildProcess::ReadStatus::line) ...
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/line_socket.hpp"

namespace icub {

struct ChildProcessOptions {
  std::filesystem::path stderr_file;  // "": the child writes on our stderr
  int socket_fd = -1;                 // -1: the socket is its stdin and stdout; else this fd
};

class ChildProcess {
 public:
  // Starts argv[0] (searched on PATH). icub::Error (field "command") when it cannot be started
  // (no such program, not executable).
  explicit ChildProcess(const std::vector<std::string>& argv, ChildProcessOptions options = {});
  ~ChildProcess();  // kills the process group (if still running) and reaps the child
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  // Sends one line (a newline is added); false when the child no longer reads.
  bool send_line(const std::string& line) { return lines_.send_line(line); }

  using ReadStatus = LineSocket::ReadStatus;
  // Waits at most `timeout_ms` for the next line (without its newline) into `line`.
  ReadStatus read_line(std::string& line, int timeout_ms, std::size_t max_bytes) {
    return lines_.read_line(line, timeout_ms, max_bytes);
  }

  // Closes our side of the socket for writing: the child reads the end of its input.
  void close_input();
  // Closes its input, waits at most `timeout_ms` for the child to exit by itself, then kills its
  // group; reaps it.
  void finish(int timeout_ms);
  // How the child ended ("exited with status 3", "was killed by signal 9 (Killed)"); reaps it if
  // it has exited; "is still running" otherwise.
  std::string exit_description();
  // Whether it has been reaped after exiting with status 0.
  bool exited_cleanly() const;
  // Once reaped: its CPU seconds (user + system) and peak resident size.
  double cpu_seconds() const { return cpu_s_; }
  double peak_rss_mb() const { return peak_rss_mb_; }
  // The last non-empty line the child wrote on its stderr file (at most 300 characters).
  std::string last_stderr_line() const;

 private:
  void kill_group();
  bool reap(bool wait);  // true once reaped

  pid_t pid_ = -1;
  int socket_ = -1;
  LineSocket lines_{-1};
  std::optional<int> status_;  // once reaped
  double cpu_s_ = 0.0, peak_rss_mb_ = 0.0;
  bool input_closed_ = false;
  std::filesystem::path stderr_file_;
};

}  // namespace icub
