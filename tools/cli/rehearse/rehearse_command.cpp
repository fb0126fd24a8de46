// `icub-twin rehearse`: a table-top session typed at a prompt (scenarios/rehearsal.hpp), the
// twin running in real time between commands, an optional live view in a browser
// (cli/rehearse/live_view_server.hpp), and the session saved as a scenario `run` replays.
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "cli/recognizer_flags.hpp"
#include "cli/rehearse/line_reader.hpp"
#include "cli/rehearse/live_frames.hpp"
#include "cli/rehearse/live_view_server.hpp"
#include "common/error.hpp"
#include "scenarios/rehearsal.hpp"

namespace icub::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct RehearseArguments {
  std::string scenario;
  std::string scene;
  std::string mode = "table-top";
  std::optional<std::uint64_t> seed;
  std::string serve;
  std::string record;
  double speed = 1.0;
  double live_fps = 10;
  RecognizerFlags recognizer;
};

// Lines typed at the terminal, handed to the twin's thread one at a time: the prompt comes back
// after the line's reply has been printed. The reading thread shares its state, so it may
// outlive this object while blocked in readline when the session ends another way.
class TerminalInput {
 public:
  explicit TerminalInput(std::shared_ptr<LineReader> reader) : state_(std::make_shared<State>()) {
    std::thread([state = state_, reader] { loop(*state, *reader); }).detach();
  }
  ~TerminalInput() {
    {
      const std::lock_guard lock(state_->mutex);
      state_->stopping = true;
    }
    state_->changed.notify_all();
  }
  TerminalInput(const TerminalInput&) = delete;
  TerminalInput& operator=(const TerminalInput&) = delete;

  // The next typed line, waiting at most `wait`; "\x04" at the end of input.
  std::optional<std::string> take(std::chrono::milliseconds wait) {
    std::unique_lock lock(state_->mutex);
    state_->changed.wait_for(lock, wait, [this] { return state_->line.has_value(); });
    return std::exchange(state_->line, std::nullopt);
  }
  void answered() {
    {
      const std::lock_guard lock(state_->mutex);
      state_->answered = true;
    }
    state_->changed.notify_all();
  }

 private:
  struct State {
    std::mutex mutex;
    std::condition_variable changed;
    std::optional<std::string> line;
    bool answered = false;
    bool stopping = false;
  };

  static void loop(State& state, LineReader& reader) {
    while (true) {
      const std::optional<std::string> line = reader.read();
      std::unique_lock lock(state.mutex);
      if (state.stopping) return;
      state.line = line.value_or("\x04");
      state.answered = false;
      state.changed.notify_all();
      if (!line) return;
      state.changed.wait(lock, [&state] { return state.answered || state.stopping; });
      if (state.stopping) return;
    }
  }

  std::shared_ptr<State> state_;
};

scenarios::ScenarioSpec base_spec(const RehearseArguments& a) {
  const std::map<std::string, std::string> shipped{{"table-top", "table-top.yaml"},
                                                   {"human", "on-the-fly-human.yaml"},
                                                   {"robot", "on-the-fly-robot.yaml"}};
  const auto found = shipped.find(a.mode);
  if (found == shipped.end())
    throw usage_error("'" + a.mode + "' is not table-top, human or robot", "mode");
  const std::string file = a.scenario.empty()
                               ? scenarios::shipped_scenarios_directory() + "/" + found->second
                               : a.scenario;
  scenarios::ScenarioSpec spec = scenarios::load_scenario_spec(file);
  if (to_string(spec.mode) != a.mode) {
    throw usage_error("is a " + to_string(spec.mode) + "-mode scenario; give --mode " +
                          to_string(spec.mode) + " to rehearse it",
                      "scenario");
  }
  if (!a.scene.empty()) spec.world.scene = std::filesystem::absolute(a.scene).string();
  if (a.seed) scenarios::set_seed(spec, *a.seed);
  a.recognizer.apply(spec);
  return spec;
}

class RehearsalLoop {
 public:
  RehearsalLoop(const RehearseArguments& a, scenarios::ScenarioSpec spec)
      : a_(a), orbit_(orbit_of(spec.world.scene)), rehearsal_(std::move(spec)) {
    rehearsal_.set_step_observer([this] { during_step(); });
  }

  void attach(LiveViewServer* server) { server_ = server; }

  void run(const std::shared_ptr<LineReader>& shared_reader) {
    LineReader& reader = *shared_reader;
    TerminalInput input(shared_reader);
    reader.set_completions(rehearsal_.completions());
    auto last = Clock::now();
    const auto frame_wait = std::chrono::milliseconds(static_cast<int>(1000 / a_.live_fps));
    while (true) {
      if (const auto line = input.take(std::min(frame_wait, std::chrono::milliseconds(50)))) {
        if (*line == "\x04") {
          std::cout << "\n";
          break;
        }
        const bool quit = execute(*line, "terminal");
        reader.set_completions(rehearsal_.completions());
        if (quit) break;
        input.answered();
        last = Clock::now();
      }
      if (server_ != nullptr) {
        for (const PageMessage& message : server_->take_messages()) {
          if (message.kind == PageMessage::Kind::camera) {
            orbit_.azimuth = message.azimuth;
            orbit_.elevation = std::clamp(message.elevation, -10.0, 89.0);
            orbit_.distance = std::clamp(message.distance, 0.3, 6.0);
          } else {
            std::cout << "\n[page] " << message.text << std::endl;
            execute(message.text, "page");
            reader.set_completions(rehearsal_.completions());
          }
        }
      }
      const auto now = Clock::now();
      if (a_.speed > 0) {
        const double wall = std::min(std::chrono::duration<double>(now - last).count(), 0.2);
        rehearsal_.idle(wall * a_.speed);
      }
      last = now;
      publish_if_due(true);
    }
    save_recording();
  }

 private:
  // Runs one line; true for quit (from the terminal; a page cannot end the session).
  bool execute(const std::string& line, const std::string& from) {
    anchor_wall_ = Clock::now();
    anchor_sim_ = rehearsal_.time();
    scenarios::RehearsalReply reply = rehearsal_.execute(line);
    if (reply.quit && from == "terminal") return true;
    if (reply.quit) reply = {{"quit is typed at the terminal"}, false, false};
    for (const std::string& text : reply.lines) std::cout << text << "\n";
    std::cout.flush();
    if (server_ != nullptr) {
      const nlohmann::json message{{"type", "reply"},
                                   {"command", line},
                                   {"from", from},
                                   {"ok", reply.ok},
                                   {"lines", reply.lines}};
      // A line typed in another encoding must not end the session: bad bytes become U+FFFD.
      server_->broadcast(message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    }
    if (reply.ok && !reply.lines.empty()) save_recording();
    publish_if_due(false);
    return false;
  }

  void save_recording() {
    if (a_.record.empty()) return;
    try {
      rehearsal_.save(a_.record);
    } catch (const Error& e) {
      std::cout << "cannot record to " << a_.record << ": " << e.message() << "\n";
    }
  }

  // Mid-command: the twin keeps to the wall clock (at --speed) and the view keeps updating.
  void during_step() {
    if (a_.speed > 0) {
      const double ahead = (rehearsal_.time() - anchor_sim_) / a_.speed -
                           std::chrono::duration<double>(Clock::now() - anchor_wall_).count();
      if (ahead > 0.001) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
    publish_if_due(false);
  }

  void publish_if_due(bool idle) {
    if (server_ == nullptr || server_->viewers() == 0) return;
    const auto now = Clock::now();
    if (now - last_frame_ < std::chrono::duration<double>(1.0 / a_.live_fps)) return;
    last_frame_ = now;
    LiveFrame frame = live_frame(rehearsal_, orbit_, frames_sent_++ % kFreeCameraEvery == 0);
    server_->publish(std::move(frame.pictures),
                     nlohmann::json{{"type", "status"},
                                    {"time", frame.time},
                                    {"activity", idle ? "idle" : rehearsal_.activity()},
                                    {"paused", rehearsal_.paused()}}
                         .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }

  const RehearseArguments& a_;
  Orbit orbit_;
  scenarios::Rehearsal rehearsal_;
  LiveViewServer* server_ = nullptr;
  Clock::time_point anchor_wall_ = Clock::now();
  double anchor_sim_ = 0;
  Clock::time_point last_frame_{};
  long frames_sent_ = 0;
};

void rehearse(const RehearseArguments& a) {
  if (!(a.speed >= 0 && a.speed <= 100)) throw usage_error("must lie in [0, 100]", "speed");
  if (!(a.live_fps > 0 && a.live_fps <= 60)) throw usage_error("must lie in (0, 60]", "live-fps");
  scenarios::ScenarioSpec spec = base_spec(a);
  std::unique_ptr<LiveViewServer> server;
  if (!a.serve.empty()) server = std::make_unique<LiveViewServer>(a.serve);
  std::cout << "rehearse: " << a.mode << ", scene "
            << (spec.world.scene.empty() ? "(default)" : spec.world.scene) << ", seed " << spec.seed
            << (a.speed > 0 ? "" : ", the twin runs only for commands")
            << "; type help for the commands" << std::endl;
  RehearsalLoop loop(a, std::move(spec));
  if (server) {
    loop.attach(server.get());
    std::cout << "live view: " << server->url() << std::endl;
  }
  loop.run(std::make_shared<LineReader>("rehearse> "));
}

void register_rehearse_command(CLI::App& app) {
  auto a = std::make_shared<RehearseArguments>();
  auto* command = app.add_subcommand(
      "rehearse",
      "Rehearses an interaction before trying it on the robot: the twin runs in real\n"
      "time and a prompt takes the teacher's commands as in scenario scripts (name, what,\n"
      "where, point, touch, push, grasp, forget) and the rehearsal's own (place <object> at x y,\n"
      "remove, wait, pause, resume, step N, reset, save FILE.yaml, help, quit); in human and\n"
      "robot mode: show <object>, train <label>, what, forget. Tab completes commands, objects\n"
      "and labels. --serve shows the eyes, the candidates and a free camera\n"
      "live in a browser (e.g. through ssh -L 8080:127.0.0.1:8080). A saved rehearsal is a\n"
      "scenario file: `icub-twin run FILE.yaml` replays it and fails when an outcome differs.\n"
      "Example:\n"
      "  icub-twin rehearse --serve 127.0.0.1:8080 --record session.yaml");
  command
      ->add_option("--scenario", a->scenario,
                   "Scenario (of --mode) whose world, seed and pipeline to start from (default: "
                   "the shipped one of the mode; its script is not run)")
      ->check(input_file());
  command->add_option("--scene", a->scene, "Scene YAML instead of the scenario's")
      ->check(input_file());
  command
      ->add_option(
          "--mode", a->mode,
          "table-top, or human / robot: the teacher shows catalogue objects (show <object>, "
          "train <label>, what), each command a session of its own (default scenarios: "
          "on-the-fly-human.yaml, on-the-fly-robot.yaml)")
      ->capture_default_str();
  command->add_option("--seed", a->seed, "Replaces the scenario's seed");
  command->add_option("--serve", a->serve,
                      "Serve the live view at IPv4:PORT (a bare PORT binds 127.0.0.1; port 0 picks "
                      "a free one and prints it)");
  command
      ->add_option("--record", a->record,
                   "Keep the session in this scenario file, rewritten after every command")
      ->check(output_file());
  command
      ->add_option("--speed", a->speed,
                   "Simulated seconds per wall-clock second (1: real time; 0: the twin runs only "
                   "for commands, as fast as it can)")
      ->capture_default_str();
  command->add_option("--live-fps", a->live_fps, "Live-view frames per second")
      ->capture_default_str();
  a->recognizer.add_to(*command);
  command->callback([a] { rehearse(*a); });
}

const CommandRegistration registration{"rehearse", register_rehearse_command};

}  // namespace
}  // namespace icub::cli
