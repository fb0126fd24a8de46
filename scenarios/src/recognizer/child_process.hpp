// A child process the twin talks to in lines: its stdin and stdout are one Unix socket (a dead
// child is then an error on send, never a SIGPIPE), its stderr goes to a file whose last line
// errors quote, and it leads its own process group, so that ending it ends whatever it started.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace icub::scenarios {

class ChildProcess {
 public:
  // Starts argv[0] (searched on PATH) with `stderr_file` as its stderr. icub::Error when it
  // cannot be started (no such program, not executable).
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file);
  ~ChildProcess();  // kills the process group (if still running) and reaps the child
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Sends one line (a newline is added); false when the child no longer reads.
  bool send_line(const std::string& line);

  enum class ReadStatus { line, timeout, closed, too_long };
  // Waits at most `timeout_ms` for the next line (without its newline) into `line`.
  ReadStatus read_line(std::string& line, int timeout_ms, std::size_t max_bytes);

  // Waits at most `timeout_ms` for the child to exit by itself, then kills its group; reaps it.
  void finish(int timeout_ms);
  // How the child ended ("exited with status 3", "was killed by signal 9"); reaps it if it has
  // exited; "is still running" otherwise.
  std::string exit_description();
  // The last non-empty line the child wrote on stderr (at most 300 characters).
  std::string last_stderr_line() const;

 private:
  void kill_group();

  pid_t pid_ = -1;
  int socket_ = -1;
  std::optional<int> status_;  // once reaped
  std::string buffer_;         // bytes read past the last line
  std::filesystem::path stderr_file_;
};

}  // namespace icub::scenarios
