// The cost of the recognizer protocol (docs/recognizer-protocol.md) per classify of an 80×80
// crop, against a recognizer that does no work: the twin writes the crop as PNG, sends the
// request, the peer (a Python script: json module, a line per reply) reads the line, parses it
// and answers, and the twin parses the reply. That is what the protocol adds to a recognizer's
// own compute time.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>

#include "scenarios/recognizer.hpp"
#include "scenarios/scenario_spec.hpp"

namespace {

namespace fs = std::filesystem;

// Answers at once: the label taught first, no scores, no representation.
constexpr const char* kEchoRecognizer = R"(#!/usr/bin/python3
import json, sys
labels = []
for line in sys.stdin:
    request = json.loads(line)
    reply = {"id": request["id"], "ok": True}
    if request["op"] == "hello":
        reply.update(protocol=1, name="echo")
    elif request["op"] == "teach":
        labels.append(request["label"])
    elif request["op"] == "classify":
        reply["label"] = labels[0]
    sys.stdout.write(json.dumps(reply) + "\n")
    sys.stdout.flush()
    if request["op"] == "bye":
        break
)";

void BM_ProtocolClassify80x80(benchmark::State& state) {
  const fs::path script =
      fs::temp_directory_path() / ("icub-echo-recognizer-" + std::to_string(::getpid()) + ".py");
  std::ofstream(script) << kEchoRecognizer;
  fs::permissions(script, fs::perms::owner_all);
  icub::scenarios::ScenarioSpec spec;
  spec.recognizer.command = {script.string()};
  {
    const auto recognizer = icub::scenarios::make_recognizer(spec);
    cv::Mat crop(80, 80, CV_8UC3);
    cv::randu(crop, 0, 255);
    recognizer->teach("mug", {crop});
    recognizer->teach("car", {crop});
    for (auto _ : state) benchmark::DoNotOptimize(recognizer->classify(crop));
  }
  fs::remove(script);
}
BENCHMARK(BM_ProtocolClassify80x80)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
