// The shipped on-the-fly-human scenario with recognizers outside the twin's process: through
// `serve-recognizer` (the built-in pipeline behind the protocol) every metric equals the
// in-process run's except the compute timings; with the Python example (colour histograms + HOG)
// the scenario runs end to end and the example, which learns only what it is taught, names the
// objects far above chance, and so does the example C++ plugin (16×16 thumbnails).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_command.hpp"

namespace icub::testing {
namespace {

const std::string cli = ICUB_TWIN_CLI;
const std::string source = ICUB_TWIN_SOURCE_DIR;

// `must_succeed`: the scenario's criteria (made for the paper's pipeline) must all be met; the
// examples' toy recognizers need only learn well above chance.
nlohmann::json run_on_the_fly_human(const std::string& name, const std::string& flags,
                                    bool must_succeed = true) {
  const std::string report = ::testing::TempDir() + "external-" + name;
  std::filesystem::remove_all(report);
  const auto result =
      run_command(cli + " -q run " + source + "/scenarios/on-the-fly-human.yaml --report " +
                  report + " " + flags);
  if (must_succeed)
    EXPECT_EQ(result.exit_code, 0) << result.err << result.out;
  else
    EXPECT_TRUE(result.exit_code == 0 || result.exit_code == 1) << result.err << result.out;
  return nlohmann::json::parse(read_text_file(report + "/report.json"));
}

// Timings, and how the built-in learner counts its updates (one deferred fit), depend on where
// the recognizer runs; nothing else may.
bool depends_on_the_process(const std::string& metric) {
  for (const char* word : {"ms", "latency", "wall", "fit", "training"})
    if (metric.find(word) != std::string::npos) return true;
  return false;
}

TEST(ExternalRecognizer, TheProxyGivesTheInProcessMetricsAndThePythonExampleLearns) {
  const nlohmann::json in_process = run_on_the_fly_human("in-process", "");
  const nlohmann::json proxy =
      // The served pipeline's first classify fits the SVM: on a loaded machine that can take
      // longer than the default wait, and this test compares metrics, not times.
      run_on_the_fly_human("proxy", "--recognizer-command '" + cli +
                                        " serve-recognizer' --recognizer-timeout-ms 120000");
  EXPECT_EQ(proxy["versions"]["recognizer"], "icub-twin pipeline (serve-recognizer) 0.1.0");
  std::size_t compared = 0;
  for (const auto& [metric, value] : in_process["metrics"].items()) {
    if (depends_on_the_process(metric)) continue;
    ASSERT_TRUE(proxy["metrics"].contains(metric)) << metric;
    EXPECT_EQ(proxy["metrics"][metric], value) << metric;
    ++compared;
  }
  EXPECT_GE(compared, 10u);
  EXPECT_TRUE(proxy["metrics"].contains("code_msd_mean"));  // codes came over the protocol

  const nlohmann::json python = run_on_the_fly_human(
      "python", "--recognizer-command " + source + "/examples/recognizers/colour_histogram.py");
  EXPECT_EQ(python["versions"]["recognizer"], "colour-histogram-hog 1.0");
  EXPECT_GE(python["metrics"]["frame_accuracy"].get<double>(), 0.5);  // four objects: chance 0.25
  EXPECT_FALSE(python["metrics"].contains("code_msd_mean"));          // no codes: the metric is n/a

  const nlohmann::json plugin = run_on_the_fly_human(
      "plugin", std::string("--recognizer-plugin ") + ICUB_TWIN_EXAMPLE_PLUGIN, false);
  EXPECT_EQ(plugin["versions"]["recognizer"], "tiny-image (plugin example) 1.0");
  EXPECT_GE(plugin["metrics"]["frame_accuracy"].get<double>(), 0.5);
}

// In real-time mode an external recognizer's round trip is its compute latency, as the
// pipeline's is: a recognizer that takes 150 ms per crop (20 frames/s arrive) makes the twin
// drop frames while it works, and its latency is in the report.
TEST(ExternalRecognizer, ItsRoundTripCountsInRealTimeMode) {
  const std::string dir = ::testing::TempDir() + "external-realtime";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string script = dir + "/slow.py";
  std::ofstream(script) << R"(#!/usr/bin/python3
import json, sys, time
labels = []
for line in sys.stdin:
    r = json.loads(line)
    reply = {"id": r["id"], "ok": True}
    if r["op"] == "hello":
        reply["protocol"] = 1
    elif r["op"] == "teach":
        labels.append(r["label"])
    elif r["op"] == "classify":
        time.sleep(0.15)
        reply["label"] = labels[0]
    print(json.dumps(reply), flush=True)
)";
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  const std::string scenario = dir + "/tiny.yaml";
  std::ofstream(scenario) << R"(name: realtime-external
mode: human
seed: 3
world:
  objects: {mug: mug_2, car: car_1}
defaults: {train_seconds: 1.5, what_seconds: 2}
script:
  - train mug
  - train car
  - what mug
criteria:
  - {metric: frames_processed, op: ">=", value: 1}
)";
  const std::string report = dir + "/report";
  const auto result = run_command(cli + " -q run " + scenario + " --realtime --report " + report +
                                  " --recognizer-command " + script);
  ASSERT_EQ(result.exit_code, 0) << result.err << result.out;
  const auto metrics = nlohmann::json::parse(read_text_file(report + "/report.json"))["metrics"];
  EXPECT_GE(metrics["latency_ms.total"].get<double>(), 150.0);
  EXPECT_GT(metrics["frames_dropped_fraction"].get<double>(), 0.5);  // ~2 of 3 frames dropped
}

}  // namespace
}  // namespace icub::testing
