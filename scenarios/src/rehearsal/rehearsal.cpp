#include "scenarios/rehearsal.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "runner/exploration_runner.hpp"
#include "runner/runner_context.hpp"
#include "runner/tabletop_runner.hpp"
#include "scenarios/scenario_report.hpp"
#include "scenarios/scenario_runner.hpp"
#include "sim/model/scene_spec.hpp"
#include "sim/objects/object_catalogue.hpp"

namespace icub::scenarios {
namespace {

constexpr const char* kSource = "command";  // what a refused line's message names

const char* kTableTopHelp[] = {
    "teacher (as in scenario scripts):",
    "  name <object>              the teacher points at a scene object and names it",
    "  name: {label: L, object: O}",
    "  what <label> | what: {object: O, expect: L}   what is this?",
    "  where <label>              which candidate is it?",
    "  point|touch|push|grasp <label>",
    "  forget <label> | forget all",
    "  place <object> at <x> <y>  stand a scene object on the table (world metres)",
    "  remove <object>            take it off the table",
    "  wait <seconds>             let the twin run",
    "rehearsal:",
    "  pause | resume             stop / restart the twin's clock between commands",
    "  step <N>                   run N simulation steps (also when paused)",
    "  reset                      the table and the robot as at the start, nothing learned",
    "  save <FILE.yaml>           write the session as a scenario `icub-twin run` replays",
    "  help | quit",
};

const char* kExplorationHelp[] = {
    "teacher (as in scenario scripts):",
    "  show <object>              the teacher shows a catalogue object: what is this?",
    "  train <label>              teach the object shown last (or world.objects' one) as <label>",
    "  train: {label: L, object: O, seconds: S}",
    "  what <label>               show the object shown last (or world.objects' one) again",
    "  what: {object: O, expect: L, seconds: S}",
    "  forget <label> | forget all",
    "rehearsal:",
    "  reset                      nothing learned, the recording restarted",
    "  save <FILE.yaml>           write the session as a scenario `icub-twin run` replays",
    "  help | quit",
};

std::vector<std::string> command_words(ScenarioMode mode) {
  std::vector<std::string> all{"reset", "save", "help", "quit"};
  std::vector<CommandKind> kinds{CommandKind::what, CommandKind::forget};
  if (mode == ScenarioMode::tabletop) {
    all.insert(all.end(), {"pause", "resume", "step"});
    kinds.insert(kinds.end(), {CommandKind::name, CommandKind::where, CommandKind::point,
                               CommandKind::touch, CommandKind::push, CommandKind::grasp,
                               CommandKind::place, CommandKind::remove, CommandKind::wait});
  } else {
    all.push_back("show");
    kinds.push_back(CommandKind::train);
  }
  for (const CommandKind kind : kinds) all.push_back(to_string(kind));
  return all;
}

std::string first_word(const std::string& line) {
  std::istringstream in(line);
  std::string word;
  in >> word;
  if (!word.empty() && word.back() == ':') word.pop_back();
  return word;
}

// The closest known word, for "did you mean".
std::string closest(const std::string& word, const std::vector<std::string>& known) {
  std::string best;
  size_t best_distance = 3;  // more than two edits away is no suggestion
  for (const auto& candidate : known) {
    const auto d = static_cast<size_t>(sim::edit_distance(word, candidate));
    if (d < best_distance) best = candidate, best_distance = d;
  }
  return best;
}

RehearsalReply refused(const std::string& message) {
  RehearsalReply reply;
  reply.ok = false;
  reply.lines.push_back(message);
  return reply;
}

// A label as a YAML double-quoted scalar, so that what was typed stays one value.
std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool is_action(CommandKind kind) {
  return kind == CommandKind::point || kind == CommandKind::touch || kind == CommandKind::push ||
         kind == CommandKind::grasp;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

}  // namespace

struct Rehearsal::Impl {
  explicit Impl(ScenarioSpec spec) : base(std::move(spec)) {
    if (base.mode == ScenarioMode::stability)
      throw usage_error("the stability mode has no teacher to rehearse", "mode");
    base.script.clear();
    if (tabletop()) {
      const sim::SceneSpec scene = sim::load_scene_spec(
          base.world.scene.empty() ? sim::default_scene_path() : base.world.scene);
      timestep = scene.timestep;
    }
    start();
  }

  bool tabletop() const { return base.mode == ScenarioMode::tabletop; }

  void start() {
    table.reset();
    exploration.reset();
    context.reset();
    result = ScenarioResult{};
    context = std::make_unique<RunContext>(RunContext{base, options, result, false, 0.0});
    if (tabletop()) {
      table = std::make_unique<TabletopRunner>(*context);
      table->start();
      if (observer) table->table().set_step_observer(observer);
    } else {
      exploration = std::make_unique<ExplorationRunner>(*context);
      exploration->on_frame = [this](const sim::Frame& frame, const FrameRecord& record) {
        last_frame = frame.rgb.clone();
        draw_overlay(last_frame, record);
        frame_time = record.t;
        if (observer) observer();
      };
    }
    recorded.clear();
    idle_steps = 0;
    idle_remainder = 0;
    shown.reset();
    taught.clear();
    last_frame.release();
    frame_time = 0;
  }

  // Simulated seconds; in an exploration session, the time of its latest frame.
  double now() const {
    return tabletop() ? table->table().time() : std::max(context->clock, frame_time);
  }

  std::vector<std::string> labels() const {
    return tabletop() ? table->named_labels() : exploration->recognizer().labels();
  }

  // Lines of the timeline added since `from`.
  std::vector<std::string> events_since(size_t from) const {
    std::vector<std::string> lines;
    for (size_t i = from; i < result.timeline.size(); ++i) {
      const TimelineEvent& e = result.timeline[i];
      if (e.kind == "command") continue;  // the teacher typed it
      std::ostringstream text;
      text << std::fixed << std::setprecision(2) << "[" << e.t << " s] " << e.kind << ": "
           << e.text;
      lines.push_back(text.str());
    }
    return lines;
  }

  // The idle time since the last recorded command, as a `wait` in the recording.
  void record_idle_time() {
    if (idle_steps == 0) return;
    ScenarioCommand wait;
    wait.kind = CommandKind::wait;
    wait.seconds = static_cast<double>(idle_steps) * timestep;
    recorded.push_back(wait);
    idle_steps = 0;
  }

  void run_steps(long steps) {
    if (steps <= 0) return;
    table->table().wait(static_cast<double>(steps) * timestep);
    idle_steps += steps;
  }

  // Exploration modes, as the script's long forms: `show O` asks what the catalogue object O
  // is; `train L` teaches the object shown last (else world.objects' one for L); `what L` shows
  // the object taught as L (else world.objects' one) and expects L.
  std::optional<std::string> exploration_line(const std::string& line, std::string& error) const {
    std::istringstream in(line);
    std::string word, argument, extra;
    in >> word >> argument;
    if (in >> extra || argument.empty() || word.back() == ':') return std::nullopt;
    if (word == "show") {
      if (!sim::ObjectCatalogue::builtin().contains(argument)) {
        std::vector<std::string> names;
        for (const auto& o : sim::ObjectCatalogue::builtin().objects()) names.push_back(o.name);
        error = "no catalogue object '" + argument +
                "' (closest: " + joined(sim::close_names(argument, names, 3)) +
                "; icub-twin objects lists them)";
        return std::nullopt;
      }
      return "what: {object: " + argument + "}";
    }
    if (word != "train" && word != "what") return std::nullopt;
    std::optional<std::string> object;
    if (word == "train") object = shown;
    if (!object && word == "what" && taught.contains(argument)) object = taught.at(argument);
    if (!object && base.world.objects.contains(argument)) object = base.world.objects.at(argument);
    if (!object) {
      error = "no object for '" + argument + "': " +
              (word == "train" ? "show one first (show <object>)" : "teach it first (train)") +
              " or use " + word + ": {label: " + argument + ", object: <catalogue object>}";
      return std::nullopt;
    }
    return word == "train"
               ? "train: {label: " + yaml_quoted(argument) + ", object: " + *object + "}"
               : "what: {object: " + *object + ", expect: " + yaml_quoted(argument) + "}";
  }

  RehearsalReply script_command(const std::string& typed) {
    std::string line = typed, error;
    if (!tabletop()) {
      if (const auto rewritten = exploration_line(typed, error)) line = *rewritten;
      if (!error.empty()) return refused(error);
    }
    ScenarioCommand command;
    try {
      command = parse_script_command(line, base, kSource);
    } catch (const Error& e) {
      return refused(describe(e) + " (help lists the commands)");
    }
    if (const auto refusal = check_names(command)) return refused(*refusal);
    record_idle_time();
    const size_t from = result.timeline.size();
    activity = typed;
    try {
      command.outcome =
          tabletop() ? table->execute(command) : exploration->execute(command, recorded.size());
    } catch (const Error& e) {
      activity = "idle";
      result.timeline.resize(from);
      return refused(e.message());
    }
    activity = "idle";
    if (command.kind == CommandKind::train) taught[command.label] = command.object;
    if (command.kind == CommandKind::what && command.expect.empty()) shown = command.object;
    const bool has_outcome =
        command.kind == CommandKind::what ||
        (tabletop() && (command.kind == CommandKind::where || is_action(command.kind)));
    if (!has_outcome) command.outcome.reset();
    if (command.kind == CommandKind::wait) {  // the whole steps the twin ran (World::step_for)
      command.seconds = std::ceil(command.seconds / timestep - 1e-9) * timestep;
    }
    command.line = 0;
    recorded.push_back(command);
    RehearsalReply reply;
    reply.lines = events_since(from);
    return reply;
  }

  // Labels never named and objects not in the scene, with what they are closest to.
  std::optional<std::string> check_names(const ScenarioCommand& command) const {
    const bool names_label =
        command.kind == CommandKind::where || is_action(command.kind) ||
        (command.kind == CommandKind::forget && command.label != "all") ||
        (tabletop() && command.kind == CommandKind::what && command.object.empty());
    const std::vector<std::string> known = labels();
    if (names_label && std::find(known.begin(), known.end(), command.label) == known.end()) {
      std::string text = "'" + command.label + "' was never named";
      const std::string near = closest(command.label, known);
      if (!near.empty()) text += " — did you mean '" + near + "'?";
      if (known.empty())
        text += tabletop() ? " (name an object first: name <object>)"
                           : " (teach one first: show <object>, train <label>)";
      return text;
    }
    if (!tabletop()) return std::nullopt;
    const std::vector<std::string> objects = table->table().object_names();
    const bool names_object = command.kind == CommandKind::name ||
                              command.kind == CommandKind::place ||
                              command.kind == CommandKind::remove ||
                              (command.kind == CommandKind::what && !command.object.empty());
    if (names_object &&
        std::find(objects.begin(), objects.end(), command.object) == objects.end()) {
      std::string text = "no scene object '" + command.object + "'";
      const std::string near = closest(command.object, objects);
      if (!near.empty()) text += " — did you mean '" + near + "'?";
      return text + " (on the table: " + joined(objects) + ")";
    }
    return std::nullopt;
  }

  static std::string describe(const Error& e) {
    std::string text = e.message();
    if (e.field()) text = *e.field() + ": " + text;
    return text;
  }

  ScenarioSpec base;
  RunOptions options;
  ScenarioResult result;
  std::unique_ptr<RunContext> context;
  std::unique_ptr<TabletopRunner> table;           // table-top mode
  std::unique_ptr<ExplorationRunner> exploration;  // human and robot modes
  std::vector<ScenarioCommand> recorded;
  std::function<void()> observer;
  bool paused = false;
  long idle_steps = 0;               // simulation steps run between commands, not yet recorded
  double idle_remainder = 0;         // idle seconds short of a whole step
  double timestep = 0.002;           // the scene's (table-top)
  std::optional<std::string> shown;  // exploration: the catalogue object shown last (show)
  std::map<std::string, std::string> taught;  // exploration: label → object trained as it
  cv::Mat last_frame;                         // exploration: the last frame, with its overlay
  double frame_time = 0;
  std::string activity = "idle";
};

Rehearsal::Rehearsal(ScenarioSpec base) : impl_(std::make_unique<Impl>(std::move(base))) {}

Rehearsal::~Rehearsal() = default;

RehearsalReply Rehearsal::execute(const std::string& line) {
  Impl& s = *impl_;
  const std::string word = first_word(line);
  std::istringstream in(line);
  std::string ignored, argument, extra;
  in >> ignored >> argument;
  const bool has_extra = static_cast<bool>(in >> extra);
  if (word.empty()) return {};
  if (word == "help" || word == "?") {
    RehearsalReply reply;
    if (s.tabletop())
      for (const char* text : kTableTopHelp) reply.lines.emplace_back(text);
    else
      for (const char* text : kExplorationHelp) reply.lines.emplace_back(text);
    return reply;
  }
  if (word == "quit" || word == "exit") {
    RehearsalReply reply;
    reply.quit = true;
    return reply;
  }
  const bool clock_word = word == "pause" || word == "resume" || word == "step";
  if (clock_word && !s.tabletop())
    return refused("'" + word + "' is a table-top command: in " + to_string(s.base.mode) +
                   " mode every command is a session of its own");
  if (word == "pause" || word == "resume") {
    if (!argument.empty()) return refused(word + " takes no argument");
    s.paused = word == "pause";
    return {{s.paused ? "paused: the twin runs only for commands and step N" : "running"}};
  }
  if (word == "step") {
    std::istringstream number(argument);
    long steps = 0;
    std::string rest;
    if (argument.empty() || has_extra || !(number >> steps) || (number >> rest) || steps < 1 ||
        steps > 1'000'000)
      return refused("step needs a number of simulation steps in [1, 1000000], e.g. step 50");
    s.run_steps(steps);
    std::ostringstream text;
    text << std::fixed << std::setprecision(3) << "stepped " << steps << " × " << s.timestep * 1000
         << " ms; t = " << s.now() << " s";
    return {{text.str()}};
  }
  if (word == "reset") {
    if (!argument.empty()) return refused("reset takes no argument");
    s.start();
    return {{s.tabletop()
                 ? "reset: the table as at the start, nothing learned, the recording restarted"
                 : "reset: nothing learned, the recording restarted"}};
  }
  if (word == "save") {
    if (argument.empty() || has_extra)
      return refused("save needs one file name, e.g. save my-rehearsal.yaml");
    try {
      save(argument);
    } catch (const Error& e) {
      return refused(e.message());
    }
    return {{"saved " + std::to_string(s.recorded.size()) + " commands to " + argument +
             " (replay: icub-twin run " + argument + ")"}};
  }
  const auto words = command_words(s.base.mode);
  if (std::find(words.begin(), words.end(), word) == words.end()) {
    std::string text = "unknown command '" + word + "'";
    const std::string near = closest(word, words);
    if (!near.empty()) text += " — did you mean '" + near + "'?";
    if (word == "show" || word == "train") text += " ('" + word + "' is for human and robot mode)";
    return refused(text + " (help lists the commands)");
  }
  return s.script_command(line);
}

void Rehearsal::idle(double seconds) {
  Impl& s = *impl_;
  if (!s.tabletop() || s.paused || !(seconds > 0)) return;
  s.idle_remainder += seconds;
  const long steps = static_cast<long>(std::floor(s.idle_remainder / s.timestep));
  s.idle_remainder -= static_cast<double>(steps) * s.timestep;
  s.run_steps(steps);
}

bool Rehearsal::paused() const {
  return impl_->paused;
}

double Rehearsal::time() const {
  return impl_->now();
}

ScenarioMode Rehearsal::mode() const {
  return impl_->base.mode;
}

std::vector<std::string> Rehearsal::completions() const {
  const Impl& s = *impl_;
  const auto commands = command_words(s.base.mode);
  std::set<std::string> words(commands.begin(), commands.end());
  if (s.tabletop()) {
    for (const auto& object : s.table->table().object_names()) words.insert(object);
    words.insert("at");
  } else {
    for (const auto& object : sim::ObjectCatalogue::builtin().objects()) words.insert(object.name);
    for (const auto& [label, object] : s.base.world.objects) words.insert(label);
  }
  for (const auto& label : s.labels()) words.insert(label);
  words.insert("all");
  return {words.begin(), words.end()};
}

std::string Rehearsal::activity() const {
  return impl_->activity;
}

TabletopSession::LiveImages Rehearsal::live_images(
    const std::optional<sim::LookAtCamera>& free_camera) {
  Impl& s = *impl_;
  if (s.tabletop()) return s.table->table().live_images(s.table->candidate_answers(), free_camera);
  TabletopSession::LiveImages live;
  live.left = s.last_frame;
  live.time = s.frame_time;
  return live;
}

void Rehearsal::set_step_observer(std::function<void()> observer) {
  impl_->observer = std::move(observer);
  if (impl_->table) impl_->table->table().set_step_observer(impl_->observer);
}

ScenarioSpec Rehearsal::recording(const std::string& name) const {
  const Impl& s = *impl_;
  ScenarioSpec spec = s.base;
  spec.name = name;
  spec.script = s.recorded;
  spec.criteria.clear();
  int outcomes = 0, actions = 0, successes = 0;
  for (const auto& command : s.recorded) {
    if (!command.outcome) continue;
    ++outcomes;
    if (is_action(command.kind)) {
      ++actions;
      successes += *command.outcome == "success";
    }
  }
  if (outcomes > 0) {
    spec.criteria.push_back(
        {"outcomes_matched", "==", static_cast<double>(outcomes), "commands", 0});
  }
  if (actions > 0) {
    spec.criteria.push_back(
        {"action_success_rate", ">=", static_cast<double>(successes) / actions, "fraction", 0});
  }
  return spec;
}

}  // namespace icub::scenarios
