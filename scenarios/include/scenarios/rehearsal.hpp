// Rehearsal — a table-top session driven one typed command at a time (`icub-twin rehearse`):
// the teacher's script commands exactly as in scenario files (name, what, where, forget, point,
// touch, push, grasp, place, remove, wait) plus the rehearsal's own (help, pause, resume,
// step N, reset, save FILE.yaml, quit). Every command that worked is recorded with what happened
// (the label said, the object chosen, the action's success); `save` writes a scenario file that
// `icub-twin run` replays headlessly, failing when an outcome differs (docs/rehearsal.md).
//
// Not thread-safe: one thread owns it (it owns the twin's GL context).
//
//   Rehearsal rehearsal(base_spec);            // mode table-top; the script is ignored
//   for (const auto& line : rehearsal.execute("name bottle").lines) std::cout << line << '\n';
//   rehearsal.idle(0.05);                      // the twin runs on between commands
//   rehearsal.save("my-rehearsal.yaml");
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario_spec.hpp"
#include "scenarios/tabletop_session.hpp"

namespace icub::scenarios {

struct RehearsalReply {
  std::vector<std::string> lines;  // what to print, in order
  bool ok = true;                  // false: the command was refused (the first line says why)
  bool quit = false;               // `quit` / `exit`
};

class Rehearsal {
 public:
  // `base`: the world, seed, pipeline and recognizer of the session (mode table-top).
  explicit Rehearsal(ScenarioSpec base);
  ~Rehearsal();
  Rehearsal(const Rehearsal&) = delete;
  Rehearsal& operator=(const Rehearsal&) = delete;

  // Runs one line. Mistakes (unknown command or name, a point off the table) are a refused
  // reply with one line of help; the session goes on.
  RehearsalReply execute(const std::string& line);
  // The twin runs on for `seconds` of simulated time between commands, unless paused; the time
  // is recorded as a `wait` before the next command.
  void idle(double seconds);
  bool paused() const;
  double time() const;  // simulated seconds
  ScenarioMode mode() const;
  // Words a command line may use: the commands, the scene objects and the labels named so far.
  std::vector<std::string> completions() const;
  // What the robot is doing ("idle", "push bottle", ...), for the live view.
  std::string activity() const;
  // The eyes with the candidates and their last answers drawn, and the free camera's view.
  TabletopSession::LiveImages live_images(const std::optional<sim::LookAtCamera>& free_camera);
  // Called after every simulation step, including mid-action; must not change the state.
  void set_step_observer(std::function<void()> observer);

  // The session so far as a scenario (commands with their outcomes, criteria that hold them),
  // and the same written as YAML; `save` refuses a path it cannot write, writing nothing.
  ScenarioSpec recording(const std::string& name) const;
  void save(const std::string& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The scenario file's text for `spec` (the keys the reader takes back; paths relative to
// `directory` where they can be).
std::string scenario_yaml(const ScenarioSpec& spec, const std::string& directory);

}  // namespace icub::scenarios
