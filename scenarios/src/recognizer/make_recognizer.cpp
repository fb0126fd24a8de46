// The factory of recognizer.hpp: the scenario's external process, or the built-in pipeline.
#include "recognizer/external_recognizer.hpp"
#include "scenarios/on_the_fly_learner.hpp"

namespace icub::scenarios {

std::unique_ptr<Recognizer> make_recognizer(const ScenarioSpec& spec) {
  if (!spec.recognizer.command.empty())
    return std::make_unique<ExternalRecognizer>(spec.recognizer,
                                                recognition::to_json(spec.pipeline));
  return std::make_unique<OnTheFlyLearner>(spec.pipeline);
}

}  // namespace icub::scenarios
