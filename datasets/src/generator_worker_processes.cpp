// Worker processes of the generator (generator_worker.hpp): the parent's side of each one
// (run_worker_process, on one of generate_dataset's threads) and the worker's side
// (serve_generator_worker), over a line protocol on a stream socket.
#include <optional>
#include <string>

#include "common/child_process.hpp"
#include "common/error.hpp"
#include "common/line_socket.hpp"
#include "common/option_table.hpp"
#include "datasets/generator_worker.hpp"
#include "generator_work.hpp"

namespace icub::datasets {
namespace {

constexpr std::size_t kMaxLineBytes = 16u << 20;  // the options line is the longest, a few KB
constexpr int kStopPollMs = 200;                  // how often a parent looks at the stop flag
constexpr int kExitWaitMs = 10000;  // a worker whose input has ended exits by itself within this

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
  std::optional<ChildProcess> worker;
  try {
    worker.emplace(options.worker_command,
                   ChildProcessOptions{.stderr_file = {}, .socket_fd = kGeneratorWorkerFd});
  } catch (const Error& e) {
    queue.fail(std::make_exception_ptr(
        Error("cannot start a generator worker: " + e.message()).field("worker_command")));
    return;
  }
  const PlannedSequence* current = nullptr;
  bool error_reported = false, times_read = false;
  try {
    if (!worker->send_line(worker_options_json(options).dump())) worker->close_input();
    bool input_closed = false;
    for (;;) {
      if (current == nullptr && !input_closed) {
        current = queue.next();
        if (current == nullptr || !worker->send_line(std::to_string(current->position))) {
          worker->close_input();
          input_closed = true;
        }
      }
      std::string line;
      const ChildProcess::ReadStatus read = worker->read_line(line, kStopPollMs, kMaxLineBytes);
      if (read == ChildProcess::ReadStatus::closed) break;
      if (read == ChildProcess::ReadStatus::too_long)
        throw Error("sent a line longer than " + std::to_string(kMaxLineBytes >> 20) + " MiB");
      if (read == ChildProcess::ReadStatus::timeout) {
        if (queue.stopped() && !input_closed) {  // another worker failed: stop this one too
          worker->close_input();
          input_closed = true;
        }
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
        times_read = true;
      } else {
        throw Error("sent an unknown message: '" + line.substr(0, 80) + "'");
      }
    }
  } catch (const std::exception& e) {
    queue.fail(std::make_exception_ptr(
        Error("generator worker process " + std::to_string(worker->pid()) + " " + e.what())));
    error_reported = true;
  }
  worker->finish(kExitWaitMs);
  queue.add_worker_usage(worker->cpu_seconds(), worker->peak_rss_mb());
  if (error_reported || (worker->exited_cleanly() && times_read && current == nullptr)) return;
  std::string what = "generator worker process " + std::to_string(worker->pid()) + " " +
                     worker->exit_description();
  if (current != nullptr)
    what += " while generating sequence " + current->key.id() + " (" + current->object +
            "); that sequence is left partial, and --resume redoes it";
  queue.fail(std::make_exception_ptr(Error(what)));
}

int serve_generator_worker(int fd, const SessionFactory& factory) {
  LineSocket channel(fd);
  std::string line;
  if (channel.read_line(line, -1, kMaxLineBytes) != LineSocket::ReadStatus::line)
    return 1;  // no parent
  try {
    const GeneratorOptions options = worker_options_from_json(nlohmann::json::parse(line));
    const DatasetPlan plan = plan_dataset(options);
    const SessionFactory sessions =
        factory ? factory : exploration_session_factory(options.scene.string());
    std::optional<FrameStageRecording> recording;
    if (options.record_stage_times) recording.emplace();
    const SequenceControl control{[&] { return channel.readable_now(); },
                                  [&] {
                                    if (!channel.send_line("frame"))
                                      throw Error("the parent is gone");
                                  }};
    while (channel.read_line(line, -1, kMaxLineBytes) == LineSocket::ReadStatus::line) {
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
      if (!channel.send_line(complete ? "done" : "stopped")) return 1;
    }
    const FrameStageTimes times = recording ? recording->finish() : FrameStageTimes{};
    return channel.send_line("times " + stage_times_json(times).dump()) ? 0 : 1;
  } catch (const Error& e) {
    channel.send_line("error " + error_json(e).dump());
  } catch (const std::exception& e) {
    channel.send_line("error " + error_json(Error(e.what())).dump());
  }
  return 1;
}

}  // namespace icub::datasets
