// The factory of recognizer.hpp: the scenario's plugin or external process, or the built-in
// pipeline.
#include "recognizer/external_recognizer.hpp"
#include "scenarios/on_the_fly_learner.hpp"
#include "scenarios/recognizer_plugin.hpp"

namespace icub::scenarios {

std::unique_ptr<Recognizer> make_recognizer(const ScenarioSpec& spec) {
  if (!spec.recognizer.plugin.empty())
    return load_recognizer_plugin(spec.recognizer.plugin, recognition::to_json(spec.pipeline));
  if (!spec.recognizer.command.empty())
    return std::make_unique<ExternalRecognizer>(spec.recognizer,
                                                recognition::to_json(spec.pipeline));
  return std::make_unique<OnTheFlyLearner>(spec.pipeline);
}

}  // namespace icub::scenarios
