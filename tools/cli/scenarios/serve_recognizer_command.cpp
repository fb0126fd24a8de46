// `icub-twin serve-recognizer`: the built-in pipeline behind the recognizer protocol
// (docs/recognizer-protocol.md) on stdin/stdout — the proxy that lets a scenario run the same
// recognizer in-process and out-of-process, and a reference implementation of the protocol:
//   recognizer: {command: [icub-twin, serve-recognizer]}
// The hello's settings are the pipeline options (the scenario's `pipeline:` keys). Replies carry
// the label, the scores, the representation and the codes, so every metric can be computed.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "cli/command_registry.hpp"
#include "cli/version.hpp"
#include "common/error.hpp"
#include "scenarios/on_the_fly_learner.hpp"

namespace icub::cli {
namespace {

using nlohmann::json;

cv::Mat read_crop(const json& path) {
  const std::string file = path.get<std::string>();
  cv::Mat crop = cv::imread(file, cv::IMREAD_COLOR);
  if (crop.empty()) throw Error("cannot read the crop").file(file);
  return crop;
}

json codes_to_json(const recognition::Codes& codes) {
  json entries = json::array();
  for (Eigen::Index c = 0; c < codes.outerSize(); ++c)
    for (recognition::Codes::InnerIterator it(codes, c); it; ++it)
      entries.push_back({it.row(), it.col(), it.value()});
  return {{"rows", codes.rows()}, {"cols", codes.cols()}, {"entries", entries}};
}

// One request in, one reply out; false after bye.
bool answer(const json& request, std::unique_ptr<scenarios::OnTheFlyLearner>& learner,
            json& reply) {
  const std::string op = request.at("op").get<std::string>();
  if (op == "hello") {
    const json& settings = request.value("settings", json::object());
    learner = std::make_unique<scenarios::OnTheFlyLearner>(
        settings.empty() ? recognition::PipelineOptions{}
                         : recognition::pipeline_options_from_json(settings));
    reply["protocol"] = 1;
    reply["name"] = "icub-twin pipeline (serve-recognizer)";
    reply["version"] = ICUB_TWIN_VERSION;
    reply["settings"] = recognition::to_json(learner->options());
    return true;
  }
  if (op == "bye") return false;
  if (!learner) throw Error("the first request must be hello");
  if (op == "teach") {
    std::vector<cv::Mat> crops;
    for (const json& path : request.at("crops")) crops.push_back(read_crop(path));
    learner->teach(request.at("label").get<std::string>(), crops);
  } else if (op == "forget") {
    learner->forget(request.at("label").get<std::string>());
  } else if (op == "classify") {
    const cv::Mat crop = read_crop(request.at("crop"));
    const auto result = learner->classify(crop);
    if (!result) {
      reply["label"] = nullptr;
      return true;
    }
    reply["label"] = result->label;
    const auto labels = learner->labels();
    json scores = json::object();
    for (std::size_t i = 0; i < labels.size(); ++i)
      scores[labels[i]] = result->scores[static_cast<Eigen::Index>(i)];
    reply["scores"] = scores;
    if (result->z)
      reply["representation"] = std::vector<float>(result->z->begin(), result->z->end());
    if (const auto codes = learner->codes(crop)) reply["codes"] = codes_to_json(*codes);
  } else {
    throw Error("unknown op '" + op + "'");
  }
  reply["labels"] = learner->labels();
  return true;
}

void serve() {
  std::unique_ptr<scenarios::OnTheFlyLearner> learner;
  std::string line;
  bool open = true;
  while (open && std::getline(std::cin, line)) {
    json reply = {{"id", nullptr}, {"ok", true}};
    try {
      const json request = json::parse(line);
      reply["id"] = request.at("id");
      open = answer(request, learner, reply);
    } catch (const std::exception& e) {
      reply["ok"] = false;
      reply["error"] = e.what();
    }
    std::cout << reply.dump() << '\n' << std::flush;
  }
}

void register_serve_recognizer_command(CLI::App& app) {
  auto* command =
      app.add_subcommand("serve-recognizer",
                         "Serve the built-in pipeline over the recognizer protocol on stdin/stdout "
                         "(docs/recognizer-protocol.md): a scenario runs it out-of-process with\n"
                         "  recognizer: {command: [icub-twin, serve-recognizer]}\n"
                         "or `run FILE --recognizer-command 'icub-twin serve-recognizer'`.");
  command->callback([] { serve(); });
}

const CommandRegistration registration{"serve-recognizer", register_serve_recognizer_command};

}  // namespace
}  // namespace icub::cli
