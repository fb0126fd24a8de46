// ScenarioSpec — one scenario file (scenarios/*.yaml) as a value: the world, the mode, the
// recognition pipeline, the teacher's script and the criteria to meet. The scenario runner
// (scenarios/scenario_runner.hpp) acts it out; the reports echo it.
//
// The YAML reader is strict, like the scene reader (sim/model/scene_spec.hpp): unknown keys, wrong
// types and bad values are errors naming the file, the line and the field, e.g.
// `on-the-fly-human.yaml:21: script[3].train.seconds: must be > 0`.
//
// File shape (every key but `name`, `mode` and `script` is optional):
//
//   name: on-the-fly-human
//   mode: human                   # human | robot | table-top | stability
//   seed: 1                       # seeds every choice (sessions, dictionary, folds)
//   realtime: false               # true: drop the frames the pipeline is too slow for
//   world:
//     scene: ""                   # scene YAML, relative to the scenario file; "" = default
//     day: {index: 1, seed: 1}    # acquisition day (sim/exploration/acquisition_day.hpp)
//     test_day: {index: 2, seed: 5}  # optional other day for `what` (default: the same day)
//     frame_rate: 20
//     objects: {mug: mug_2}       # label → catalogue object, so `train mug` knows what to show
//   pipeline: {coder.type: bce, pooling.type: max, dictionary.size: 128, classifier.type: rls}
//                                 # the pipeline options' dotted names (docs/scenarios.md)
//   voting: {buffer: 15, share: 0.75}
//   defaults: {train_seconds: 8, what_seconds: 4}
//   script:
//     - train mug                            # shows world.objects[mug] for train_seconds
//     - train: {label: car, object: car_1, seconds: 6}
//     - what: {object: mug_2, expect: mug, seconds: 3}
//     - forget mug                           # or `forget all`
//     - name: {label: mug, object: mug}      # table-top: the teacher names a scene object
//     - where mug                            # table-top: which candidate is the mug?
//     - push mug                             # point | touch | push | grasp
//     - place mug at 0.35 -0.1               # table-top: move a scene object (world x y, m)
//     - remove mug                           # table-top: take it off the table
//     - wait 0.5                             # table-top: let the twin run (s)
//     - push: {label: mug, outcome: success} # what happened when it was recorded
//   stability: {coders: [sc, llc, bce], shift: 2, objects: [mug_2], seconds: 3}
//   criteria:
//     - {metric: voted_accuracy, op: ">=", value: 0.8, units: fraction}
//
//   ScenarioSpec spec = load_scenario_spec("scenarios/on-the-fly-human.yaml");
//   nlohmann::json echo = to_json(spec);
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/enum_names.hpp"
#include "recognition/pipeline.hpp"
#include "sim/exploration/acquisition_day.hpp"

namespace icub::scenarios {

enum class ScenarioMode { human, robot, tabletop, stability };
inline constexpr auto kScenarioModeNames =
    enum_names<ScenarioMode>("mode", {{ScenarioMode::human, "human"},
                                      {ScenarioMode::robot, "robot"},
                                      {ScenarioMode::tabletop, "table-top"},
                                      {ScenarioMode::stability, "stability"}});
inline std::string to_string(ScenarioMode mode) {
  return kScenarioModeNames.print(mode);
}

enum class CommandKind {
  train,
  forget,
  what,
  name,
  where,
  point,
  touch,
  push,
  grasp,
  place,
  remove,
  wait
};
inline constexpr auto kCommandKindNames =
    enum_names<CommandKind>("command", {{CommandKind::train, "train"},
                                        {CommandKind::forget, "forget"},
                                        {CommandKind::what, "what"},
                                        {CommandKind::name, "name"},
                                        {CommandKind::where, "where"},
                                        {CommandKind::point, "point"},
                                        {CommandKind::touch, "touch"},
                                        {CommandKind::push, "push"},
                                        {CommandKind::grasp, "grasp"},
                                        {CommandKind::place, "place"},
                                        {CommandKind::remove, "remove"},
                                        {CommandKind::wait, "wait"}});
inline std::string to_string(CommandKind kind) {
  return kCommandKindNames.print(kind);
}

// One teacher command of the script.
struct ScenarioCommand {
  CommandKind kind = CommandKind::what;
  int line = 0;        // line in the scenario file (for run-time errors)
  std::string label;   // train/forget/name/where/point...: the class label ("all" for forget)
  std::string object;  // train/what: catalogue object shown; name/what (table-top): scene object
  std::string expect;  // what: the expected answer (a label)
  double seconds = 0;  // train/what (human, robot): how long the object is shown; wait: how long
  std::optional<int> day;  // train/what: acquisition-day override (1 = world.day, 2 = test_day)
  double x = 0, y = 0;     // place (table-top): where the object's centre goes on the table (m)
  // What happened when the script was recorded (what: the label said; table-top where and
  // actions: the scene object chosen, "success"/"failure"); a replay counts those that differ.
  std::optional<std::string> outcome;
};

struct WorldOptions {
  std::string scene;        // resolved path; empty: the default scene (models/scenes/tabletop.yaml)
  sim::AcquisitionDay day;  // the look of the training sessions
  std::optional<sim::AcquisitionDay> test_day;  // the look of the `what` sessions (default: day)
  double frame_rate = 20;                       // eye frames per simulated second
  std::map<std::string, std::string> objects;   // label → catalogue object (human, robot)
  double calibration_error_px = 0;              // robot mode: FK box offset std-dev
  int table_objects = 0;    // table-top: > 0 keeps only the scene's first N objects
  bool grasp_weld = false;  // table-top: the hand's weld fallback holds a touched grasp target
};

struct VotingOptions {
  int buffer = 15;      // frames voted over (the real app's 15)
  double share = 0.75;  // share of the buffer a label needs to be announced (the real app's 0.75)
  void check() const;   // throws icub::Error (bad_usage) naming the bad field
};

// The shift-stability experiment (mode stability): the paper's coder comparison on twin frames.
struct StabilityExperiment {
  std::vector<recognition::CoderType> coders{
      recognition::CoderType::sc, recognition::CoderType::llc, recognition::CoderType::bce};
  int shift = 2;                     // grid shift, pixels (paper Fig. 5)
  std::vector<std::string> objects;  // catalogue objects shown one after another (human mode)
  double seconds = 3;                // per object
  int frame_stride = 2;              // use every n-th frame (consecutive pairs: frames n apart)
};

struct CriterionSpec {
  std::string metric;
  std::string op;  // ">=", ">", "<=", "<", "==", "!="
  double value = 0;
  std::string units;
  int line = 0;
};

// `recognizer:` — the system under test, when it is not the built-in pipeline: a process the
// twin starts and talks to over docs/recognizer-protocol.md.
struct ExternalRecognizerSpec {
  std::vector<std::string> command;  // argv (no shell); empty: the built-in pipeline
  int timeout_ms = 10000;            // the longest wait for one reply, [1, 600000]
  std::string plugin;  // or a shared library (recognizer_plugin.hpp); not with command
};

struct ScenarioSpec {
  std::string name;
  std::string source_file;  // the YAML file it came from
  ScenarioMode mode = ScenarioMode::human;
  std::uint64_t seed = 1;
  bool realtime = false;
  WorldOptions world;
  recognition::PipelineOptions pipeline;
  ExternalRecognizerSpec recognizer;
  nlohmann::json pipeline_keys = nlohmann::json::object();  // the pipeline keys as written
  VotingOptions voting;
  double train_seconds = 8;  // defaults.train_seconds
  double what_seconds = 4;   // defaults.what_seconds
  std::vector<ScenarioCommand> script;
  StabilityExperiment stability;
  std::vector<CriterionSpec> criteria;
};

// Reads a scenario file; errors name the file, line and field.
ScenarioSpec load_scenario_spec(const std::string& path);
// Parses YAML text; relative scene paths resolve against `base_directory` (empty: the working
// directory). `source_name` is used in messages and stored as source_file.
ScenarioSpec parse_scenario_spec(const std::string& yaml_text, const std::string& source_name,
                                 const std::string& base_directory = "");

// One script command as typed (`name mug`, `place mug at 0.3 0.1`, `what: {object: mug}`), read
// as a script item of `spec`'s mode would be; errors name `source_name`.
ScenarioCommand parse_script_command(const std::string& text, const ScenarioSpec& spec,
                                     const std::string& source_name);

// Replaces the scenario's seed (`icub-twin run --seed N`) and every seed derived from it.
void set_seed(ScenarioSpec& spec, std::uint64_t seed);

// The parsed scenario, for report.json.
nlohmann::json to_json(const ScenarioSpec& spec);

// The shipped scenarios' directory (scenarios/ of the source tree).
std::string shipped_scenarios_directory();

}  // namespace icub::scenarios
