// The generator's real session factory: a planned sequence → the twin's human- or robot-mode
// exploration session (sim/exploration/exploration_session.hpp). Kept in its own file so that
// programs that inject their own sessions (tests) do not link the twin's sessions.
#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"

namespace icub::datasets {

SessionFactory exploration_session_factory(const std::string& scene_path) {
  return [scene_path](const PlannedSequence& s) -> std::unique_ptr<sim::ExplorationSession> {
    // Half a frame more than the frames asked for, so rounding never loses the last one.
    const double duration_s = (double(s.frames) + 0.5) / s.outputs.frame_rate;
    if (s.key.mode == "human") {
      sim::HumanSessionOptions o;
      o.scene_path = scene_path;
      o.object = s.object;
      o.seed = s.seed;
      o.day = s.day;
      o.duration_s = duration_s;
      o.transformation = s.transformation;
      o.outputs = s.outputs;
      return make_human_session(o);
    }
    if (s.key.mode == "robot") {
      sim::RobotSessionOptions o;
      o.scene_path = scene_path;
      o.object = s.object;
      o.seed = s.seed;
      o.day = s.day;
      o.duration_s = duration_s;
      o.outputs = s.outputs;
      return make_robot_session(o);
    }
    throw Error("unknown mode '" + s.key.mode + "'").field("SequenceKey.mode");
  };
}

}  // namespace icub::datasets
