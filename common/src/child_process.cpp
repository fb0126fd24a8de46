#include "common/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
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

namespace icub {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, ChildProcessOptions options)
    : stderr_file_(options.stderr_file) {
  if (argv.empty() || argv.front().empty()) throw Error("no program to start").field("command");
  int sockets[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    throw Error(std::string("cannot create a socket: ") + std::strerror(errno)).field("command");
  if (sockets[0] == options.socket_fd) {  // dup2 onto itself would keep close-on-exec
    const int moved = ::fcntl(sockets[0], F_DUPFD_CLOEXEC, options.socket_fd + 1);
    ::close(sockets[0]);
    sockets[0] = moved;
  }
  std::vector<std::string> arguments = argv;
  std::vector<char*> pointers;
  for (std::string& a : arguments) pointers.push_back(a.data());
  pointers.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (options.socket_fd < 0) {
    posix_spawn_file_actions_adddup2(&actions, sockets[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, sockets[0], STDOUT_FILENO);
  } else {
    posix_spawn_file_actions_adddup2(&actions, sockets[0], options.socket_fd);
    posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  }
  if (!stderr_file_.empty())
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file_.c_str(),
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
  lines_ = LineSocket(socket_);
}

ChildProcess::~ChildProcess() {
  try {
    finish(0);
  } catch (...) {
  }
}

void ChildProcess::kill_group() {
  if (pid_ > 0 && !status_) ::kill(-pid_, SIGKILL);
}

bool ChildProcess::reap(bool wait) {
  if (status_) return true;
  if (pid_ <= 0) return false;
  int status = 0;
  rusage usage{};
  pid_t done = -1;
  do {
    done = ::wait4(pid_, &status, wait ? 0 : WNOHANG, &usage);
  } while (done < 0 && errno == EINTR);
  if (done != pid_) return false;
  status_ = status;
  cpu_s_ = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  peak_rss_mb_ = double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  return true;
}

void ChildProcess::close_input() {
  if (socket_ >= 0 && !input_closed_) ::shutdown(socket_, SHUT_WR);
  input_closed_ = true;
}

void ChildProcess::finish(int timeout_ms) {
  close_input();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (pid_ > 0 && !reap(false)) {
    if (std::chrono::steady_clock::now() >= deadline) {
      kill_group();
      reap(true);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (pid_ > 0) ::kill(-pid_, SIGKILL);  // what the child started, if it outlived it
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
}

std::string ChildProcess::exit_description() {
  reap(false);
  if (!status_) return "is still running";
  if (WIFEXITED(*status_)) return "exited with status " + std::to_string(WEXITSTATUS(*status_));
  if (WIFSIGNALED(*status_)) {
    const int signal = WTERMSIG(*status_);
    return "was killed by signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
  }
  return "ended";
}

bool ChildProcess::exited_cleanly() const {
  return status_ && WIFEXITED(*status_) && WEXITSTATUS(*status_) == 0;
}

std::string ChildProcess::last_stderr_line() const {
  if (stderr_file_.empty()) return "";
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

}  // namespace icub
