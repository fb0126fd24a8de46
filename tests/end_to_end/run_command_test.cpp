// `icub-twin run` end to end on a tiny scenario (two objects shown 1.5 s each): the exit code
// contract (0 iff every criterion succeeds), report.json's criteria and metrics, JUnit XML,
// errors naming the scenario file and line, and determinism in lockstep.
#include "support/run_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace icub::testing {
namespace {

std::string write_scenario(const std::string& name, const std::string& criteria) {
  const std::string path = ::testing::TempDir() + name + ".yaml";
  std::ofstream(path) << "name: " << name << R"(
mode: human
seed: 3
world:
  objects: {mug: mug_2, car: car_1}
pipeline: {coder: bce, dictionary_size: 32, dictionary_samples: 10000}
defaults: {train_seconds: 1.5, what_seconds: 1.5}
script:
  - train mug
  - train car
  - what mug
criteria:
)" << criteria;
  return path;
}

nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(read_text_file(path));
}

TEST(RunCommand, ExitCodeReportAndJunitFollowTheCriteria) {
  const std::string dir = ::testing::TempDir() + "run-report";
  std::filesystem::remove_all(dir);
  const std::string passing =
      write_scenario("tiny-pass",
                     "  - {metric: frames_processed, op: \">\", value: 0}\n"
                     "  - {metric: simulated_s, op: \"==\", value: 4.5, units: s}\n");
  const std::string junit = ::testing::TempDir() + "tiny.xml";
  const CommandResult ok = run_command(std::string(ICUB_TWIN_CLI) + " -q run " + passing +
                                       " --report " + dir + " --junit " + junit);
  ASSERT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  const nlohmann::json report = read_json(dir + "/report.json");
  ASSERT_EQ(report["criteria"].size(), 2u);
  EXPECT_EQ(report["criteria"][0]["metric"], "frames_processed");
  EXPECT_EQ(report["criteria"][0]["status"], "success");
  EXPECT_GT(report["criteria"][0]["actual"].get<double>(), 0);
  EXPECT_TRUE(report["metrics"].contains("frame_accuracy"));
  EXPECT_TRUE(report["metrics"].contains("reaction_time_max_s"));
  EXPECT_NE(read_text_file(junit).find("<testcase"), std::string::npos);

  // Same seed, same run (lockstep): the frame answers agree.
  const std::string again_dir = dir + "-again";
  ASSERT_EQ(
      run_command(std::string(ICUB_TWIN_CLI) + " -q run " + passing + " --report " + again_dir)
          .exit_code,
      0);
  const nlohmann::json again = read_json(again_dir + "/report.json");
  EXPECT_EQ(report["frames"], again["frames"]);
  EXPECT_EQ(report["metrics"]["frame_accuracy"], again["metrics"]["frame_accuracy"]);

  const std::string failing =
      write_scenario("tiny-fail", "  - {metric: frames_processed, op: \"<\", value: 0}\n");
  const CommandResult bad = run_command(std::string(ICUB_TWIN_CLI) + " -q run " + failing);
  EXPECT_EQ(bad.exit_code, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("FAIL"), std::string::npos) << bad.out;
  EXPECT_NE(bad.err.find("criteria not met"), std::string::npos) << bad.err;
}

TEST(RunCommand, BadScenarioFileIsUsageErrorWithFileAndLine) {
  const std::string path = ::testing::TempDir() + "broken.yaml";
  std::ofstream(path) << "name: broken\nmode: human\nscript:\n  - train: {label: mug}\n";
  const CommandResult result = run_command(std::string(ICUB_TWIN_CLI) + " run " + path);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("broken.yaml:4"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("script[0].train"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace icub::testing
