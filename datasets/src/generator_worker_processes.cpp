// Worker processes of the generator (generator_worker.hpp): the parent's side of each one
// (run_worker_process, on one of generate_dataset's threads) and the worker's side
// (serve_generator_worker), over a line protocol on a stream socket.
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <optional>
#include <string>

#include "common/error.hpp"
#include "common/option_table.hpp"
#include "datasets/generator_worker.hpp"
#include "generator_work.hpp"

extern char** environ;

namespace icub::datasets {
namespace {

constexpr std::size_t kMaxLineBytes = 16u << 20;  // the options line is the longest, a few KB
constexpr int kStopPollMs = 200;                  // how often a parent looks at the stop flag

// Lines over a stream socket. Sending never raises SIGPIPE: a closed peer is an error.
class LineChannel {
 public:
  enum class Read { line, timeout, closed };
  explicit LineChannel(int fd) : fd_(fd) {}

  bool send(std::string line) {
    line += '\n';
    std::size_t sent = 0;
    while (sent < line.size()) {
      const ssize_t n = ::send(fd_, line.data() + sent, line.size() - sent, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      sent += std::size_t(n);
    }
    return true;
  }

  // The next line (without its '\n'), waiting up to timeout_ms (-1: as long as it takes).
  Read read_line(std::string& line, int timeout_ms) {
    for (;;) {
      if (const std::size_t end = buffer_.find('\n'); end != std::string::npos) {
        line.assign(buffer_, 0, end);
        buffer_.erase(0, end + 1);
        return Read::line;
      }
      if (closed_) return Read::closed;
      if (buffer_.size() > kMaxLineBytes)
        throw Error("a generator worker's message is longer than " +
                    std::to_string(kMaxLineBytes >> 20) + " MiB");
      if (!wait_readable(timeout_ms)) return Read::timeout;
      char chunk[4096];
      const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        closed_ = true;  // end of stream, or the peer is gone
        continue;
      }
      buffer_.append(chunk, std::size_t(n));
    }
  }

  // Whether the peer has sent something or closed its side, without waiting.
  bool readable_now() { return closed_ || !buffer_.empty() || wait_readable(0); }

 private:
  bool wait_readable(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    for (;;) {
      const int r = ::poll(&p, 1, timeout_ms);
      if (r < 0 && errno == EINTR) continue;
      return r > 0;
    }
  }

  int fd_;
  std::string buffer_;
  bool closed_ = false;
};

nlohmann::json error_json(const Error& e) {
  nlohmann::json j{{"message", e.message()},
                   {"kind", e.kind() == Error::Kind::bad_usage ? "usage" : "failure"}};
  if (e.file()) j["file"] = *e.file();
  if (e.line()) j["line"] = *e.line();
  if (e.field()) j["field"] = *e.field();
  return j;
}

Error error_from_json(const nlohmann::json& j) {
  Error e(j.at("message").get<std::string>(),
          j.at("kind") == "usage" ? Error::Kind::bad_usage : Error::Kind::failure);
  if (j.contains("file")) e.file(j["file"].get<std::string>());
  if (j.contains("line")) e.line(j["line"].get<int>());
  if (j.contains("field")) e.field(j["field"].get<std::string>());
  return e;
}

nlohmann::json stage_times_json(const FrameStageTimes& t) {
  return {{"wall_s", t.wall_s}, {"thread_cpu_s", t.thread_cpu_s}};
}

FrameStageTimes stage_times_from_json(const nlohmann::json& j) {
  FrameStageTimes t;
  t.wall_s = j.at("wall_s").get<decltype(t.wall_s)>();
  t.thread_cpu_s = j.at("thread_cpu_s").get<decltype(t.thread_cpu_s)>();
  return t;
}

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    return "was killed by signal " + std::to_string(s) + " (" + ::strsignal(s) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended (wait status " + std::to_string(status) + ")";
}

// A started worker: its pid and the parent's end of the socket.
struct WorkerProcess {
  pid_t pid = -1;
  int fd = -1;
};

WorkerProcess start_worker(const std::vector<std::string>& command) {
  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    throw Error(std::string("cannot create a generator worker's socket: ") + std::strerror(errno));
  int child_end = sockets[1];
  if (child_end == kGeneratorWorkerFd) {  // dup2 onto itself would keep close-on-exec
    child_end = ::fcntl(sockets[1], F_DUPFD_CLOEXEC, kGeneratorWorkerFd + 1);
    ::close(sockets[1]);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, child_end, kGeneratorWorkerFd);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(child_end);
  if (spawned != 0) {
    ::close(sockets[0]);
    throw Error("cannot start the generator worker '" + command.front() +
                "': " + std::strerror(spawned))
        .field("worker_command");
  }
  return {pid, sockets[0]};
}

}  // namespace

nlohmann::json worker_options_json(const GeneratorOptions& options) {
  return {{"options", GeneratorOptions::table().to_json(options)},
          {"scene", options.scene.string()},
          {"png_compression", options.images.png_compression},
          {"jpeg_quality", options.images.jpeg_quality},
          {"record_stage_times", options.record_stage_times}};
}

GeneratorOptions worker_options_from_json(const nlohmann::json& json) {
  GeneratorOptions o;
  GeneratorOptions::table().from_json(json.at("options"), o);
  o.scene = json.at("scene").get<std::string>();
  o.images.png_compression = json.at("png_compression").get<int>();
  o.images.jpeg_quality = json.at("jpeg_quality").get<int>();
  o.record_stage_times = json.at("record_stage_times").get<bool>();
  o.jobs = 1;
  o.shard = ShardSpec{};
  o.resume = o.verify = false;
  return o;
}

void run_worker_process(const GeneratorOptions& options, WorkQueue& queue,
                        ProgressReporter& progress) {
  WorkerProcess worker;
  try {
    worker = start_worker(options.worker_command);
  } catch (...) {
    queue.fail(std::current_exception());
    return;
  }
  LineChannel channel(worker.fd);
  const PlannedSequence* current = nullptr;
  bool closed_our_side = false, error_reported = false, usage_read = false;
  const auto close_our_side = [&] {
    if (!closed_our_side) ::shutdown(worker.fd, SHUT_WR);
    closed_our_side = true;
  };
  try {
    if (!channel.send(worker_options_json(options).dump())) close_our_side();
    for (;;) {
      if (current == nullptr && !closed_our_side) {
        current = queue.next();
        if (current == nullptr || !channel.send(std::to_string(current->position)))
          close_our_side();
      }
      std::string line;
      const LineChannel::Read read = channel.read_line(line, kStopPollMs);
      if (read == LineChannel::Read::closed) break;
      if (read == LineChannel::Read::timeout) {
        if (queue.stopped()) close_our_side();
        continue;
      }
      if (line == "frame") {
        queue.count_frame();
        progress.advance();
      } else if (line == "done" || line == "stopped") {
        if (line == "done") queue.count_generated();
        current = nullptr;
      } else if (line.rfind("error ", 0) == 0) {
        queue.fail(std::make_exception_ptr(error_from_json(nlohmann::json::parse(line.substr(6)))));
        error_reported = true;
        current = nullptr;
      } else if (line.rfind("times ", 0) == 0) {
        queue.add_stage_times(stage_times_from_json(nlohmann::json::parse(line.substr(6))));
        usage_read = true;
      } else {
        throw Error("a generator worker sent an unknown message: '" + line.substr(0, 80) + "'");
      }
    }
  } catch (const std::exception& e) {
    queue.fail(std::make_exception_ptr(Error(std::string("generator worker process ") +
                                             std::to_string(worker.pid) + ": " + e.what())));
    error_reported = true;
    ::kill(worker.pid, SIGTERM);
  }
  ::close(worker.fd);
  int status = 0;
  rusage usage{};
  while (::wait4(worker.pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  queue.add_worker_usage(double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                             1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec),
                         double(usage.ru_maxrss) / 1024.0);
  const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0 && usage_read;
  if (error_reported || (clean && current == nullptr)) return;
  std::string what =
      "generator worker process " + std::to_string(worker.pid) + " " + describe_exit(status);
  if (current != nullptr)
    what += " while generating sequence " + current->key.id() + " (" + current->object +
            "); that sequence is left partial, and --resume redoes it";
  queue.fail(std::make_exception_ptr(Error(what)));
}

int serve_generator_worker(int fd, const SessionFactory& factory) {
  LineChannel channel(fd);
  std::string line;
  if (channel.read_line(line, -1) != LineChannel::Read::line) return 1;  // no parent
  try {
    const GeneratorOptions options = worker_options_from_json(nlohmann::json::parse(line));
    const DatasetPlan plan = plan_dataset(options);
    const SessionFactory sessions =
        factory ? factory : exploration_session_factory(options.scene.string());
    std::optional<FrameStageRecording> recording;
    if (options.record_stage_times) recording.emplace();
    const SequenceControl control{[&] { return channel.readable_now(); },
                                  [&] {
                                    if (!channel.send("frame")) throw Error("the parent is gone");
                                  }};
    while (channel.read_line(line, -1) == LineChannel::Read::line) {
      std::size_t position = 0;
      try {
        position = std::stoul(line);
      } catch (const std::exception&) {
        throw Error("not a plan position: '" + line.substr(0, 80) + "'");
      }
      if (position >= plan.sequences.size())
        throw Error("plan position " + line + " is past the plan's " +
                    std::to_string(plan.sequences.size()) + " sequences");
      const bool complete = generate_sequence(options, plan.sequences[position], sessions, control);
      if (!channel.send(complete ? "done" : "stopped")) return 1;
    }
    const FrameStageTimes times = recording ? recording->finish() : FrameStageTimes{};
    return channel.send("times " + stage_times_json(times).dump()) ? 0 : 1;
  } catch (const Error& e) {
    channel.send("error " + error_json(e).dump());
  } catch (const std::exception& e) {
    channel.send("error " + error_json(Error(e.what())).dump());
  }
  return 1;
}

}  // namespace icub::datasets
