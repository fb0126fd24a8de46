// The generator's real session factory: a planned sequence → the twin's human- or robot-mode
// exploration session (sim/exploration/exploration_session.hpp). Kept in its own file so that
// programs that inject their own sessions (tests) do not link the twin's sessions.
#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"

namespace icub::datasets {

SessionFactory exploration_session_factory(const std::string& scene_path) {
  // The presets' default scene is the lab around the table (models/scenes/lab.yaml).
  const std::string scene = scene_path.empty() ? sim::lab_scene_path() : scene_path;
  return [scene](const PlannedSequence& s) -> std::unique_ptr<sim::ExplorationSession> {
    const sim::SessionCommon common{
        .scene_path = scene,
        .object = s.object,
        .seed = s.seed,
        .day = s.day,
        // Half a frame more than the frames asked for, so rounding never loses the last one.
        .duration_s = (double(s.frames) + 0.5) / s.outputs.frame_rate,
        .outputs = s.outputs,
    };
    switch (s.key.mode) {
      case sim::ExplorationMode::human:
        return sim::make_human_session(
            {.common = common, .transformation = s.transformation, .cue = s.cue});
      case sim::ExplorationMode::robot:
        return sim::make_robot_session({.common = common});
    }
    throw Error("unknown mode " + std::to_string(static_cast<int>(s.key.mode)))
        .field("SequenceKey.mode");
  };
}

}  // namespace icub::datasets
