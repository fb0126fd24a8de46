#include "recognizer/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

#include "common/error.hpp"

extern char** environ;

namespace icub::scenarios {
namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                           const std::filesystem::path& stderr_file)
    : stderr_file_(stderr_file) {
  if (argv.empty() || argv.front().empty()) throw Error("no program to start").field("command");
  int sockets[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    throw Error(std::string("cannot create a socket: ") + std::strerror(errno)).field("command");
  std::vector<std::string> arguments = argv;
  std::vector<char*> pointers;
  for (std::string& a : arguments) pointers.push_back(a.data());
  pointers.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, sockets[0], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);  // its own group, led by itself
  const int spawned = ::posix_spawnp(&pid_, arguments.front().c_str(), &actions, &attributes,
                                     pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(sockets[0]);
  if (spawned != 0) {
    ::close(sockets[1]);
    pid_ = -1;
    throw Error("cannot start '" + argv.front() + "': " +
                (spawned == ENOENT ? std::string("no such program (not on PATH?)")
                                   : std::string(std::strerror(spawned))))
        .field("command");
  }
  socket_ = sockets[1];
}

ChildProcess::~ChildProcess() {
  try {
    finish(0);
  } catch (...) {
  }
}

bool ChildProcess::send_line(const std::string& line) {
  const std::string text = line + "\n";
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = ::send(socket_, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

ChildProcess::ReadStatus ChildProcess::read_line(std::string& line, int timeout_ms,
                                                 std::size_t max_bytes) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto end = buffer_.find('\n');
    if (end != std::string::npos) {
      line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      return ReadStatus::line;
    }
    if (buffer_.size() > max_bytes) return ReadStatus::too_long;
    pollfd ready{socket_, POLLIN, 0};
    const int polled = ::poll(&ready, 1, remaining_ms(deadline));
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) return ReadStatus::timeout;
    char chunk[65536];
    const ssize_t n = ::recv(socket_, chunk, sizeof chunk, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return ReadStatus::closed;
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

void ChildProcess::kill_group() {
  if (pid_ > 0 && !status_) ::kill(-pid_, SIGKILL);
}

void ChildProcess::finish(int timeout_ms) {
  if (socket_ >= 0) {
    ::shutdown(socket_, SHUT_WR);  // the child sees the end of its input
  }
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (pid_ > 0 && !status_) {
    int status = 0;
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      status_ = status;
      break;
    }
    if (done < 0 && errno != EINTR) break;
    if (remaining_ms(deadline) == 0) {
      kill_group();
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      status_ = status;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (pid_ > 0) ::kill(-pid_, SIGKILL);  // what the child started, if it outlived it
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
}

std::string ChildProcess::exit_description() {
  if (pid_ > 0 && !status_) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) status_ = status;
  }
  if (!status_) return "is still running";
  if (WIFEXITED(*status_)) return "exited with status " + std::to_string(WEXITSTATUS(*status_));
  if (WIFSIGNALED(*status_)) return "was killed by signal " + std::to_string(WTERMSIG(*status_));
  return "ended";
}

std::string ChildProcess::last_stderr_line() const {
  std::ifstream in(stderr_file_, std::ios::binary);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long long>(in.tellg());
  in.seekg(size > 65536 ? size - 65536 : 0);  // a chatty child's log is not read whole
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > 300) last = last.substr(0, 300) + "…";
  return last;
}

}  // namespace icub::scenarios
