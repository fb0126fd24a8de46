// `icub-twin bench generate` on a tiny configuration (2 human-mode sequences × 3 frames, 2 jobs):
// the JSON has every field, the frame counts are exact, the figures are positive and consistent
// with each other (the stages add up to the workers' time, CPU per frame matches frames per CPU
// second), the temporary dataset is removed, and bad flags are usage errors naming the flag.
// No wall-clock limits are asserted.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace {
namespace fs = std::filesystem;
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;

class BenchGenerateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("icub-bench-generate-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "tmp");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BenchGenerateCommand, TinyRunReportsEveryFigureWithExactFrameCounts) {
  const fs::path json = dir_ / "bench.json";
  // TMPDIR: the command's temporary dataset goes there, so the test can see it is removed.
  const auto r = run_command("TMPDIR=" + (dir_ / "tmp").string() + " " + cli +
                             " bench generate --preset hello-icubworld --mode human --frames 3"
                             " --sequences 2 --jobs 2 --json " +
                             json.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("hello-icubworld"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_empty(dir_ / "tmp")) << "the temporary dataset was not removed";

  std::ifstream in(json);
  const nlohmann::json result = nlohmann::json::parse(in);
  EXPECT_GE(result["machine"]["cpus"].get<int>(), 1);
  EXPECT_TRUE(result["machine"].contains("load_average"));
  ASSERT_EQ(result["runs"].size(), 1u);
  const nlohmann::json& run = result["runs"][0];
  EXPECT_EQ(run["preset"], "hello-icubworld");
  EXPECT_EQ(run["mode"], "human");
  EXPECT_EQ(run["jobs"], 2);
  EXPECT_EQ(run["sequences"], 2);
  EXPECT_EQ(run["frames_per_sequence"], 3);
  EXPECT_EQ(run["frames"], 6);
  EXPECT_EQ(run["preset_frames_per_sequence"], 500);
  EXPECT_EQ(run["resolution"], nlohmann::json::array({320, 240}));
  EXPECT_EQ(run["right_eye"], false);
  EXPECT_EQ(run["png_compression"], -1);  // the generator's default, kPngFastest

  const double wall = run["wall_s"].get<double>();
  const double fps = run["frames_per_s"].get<double>();
  ASSERT_GT(wall, 0.0);
  EXPECT_NEAR(fps * wall, 6.0, 1e-6);
  EXPECT_GT(run["steady_frames_per_s"].get<double>(), 0.0);
  EXPECT_GT(run["projected_frames_per_s"].get<double>(), 0.0);
  EXPECT_GT(run["setup_s_per_sequence"].get<double>(), 0.0);
  const double cpu = run["cpu_s"].get<double>();
  ASSERT_GT(cpu, 0.0);
  EXPECT_NEAR(run["frames_per_cpu_s"].get<double>(), 6.0 / cpu, 1e-6);
  EXPECT_NEAR(run["cpu_ms_per_frame"].get<double>(), 1e3 * cpu / 6.0, 1e-6);
  // A twin with a GL context and a rendered frame takes tens of MB at least; an RSS of 64 GB
  // would be a unit error.
  EXPECT_GT(run["peak_rss_mb"].get<double>(), 50.0);
  EXPECT_LT(run["peak_rss_mb"].get<double>(), 65536.0);
  ASSERT_EQ(run["load_average"].size(), 2u);

  // Every stage is reported; the ones every frame goes through took some time; together they
  // are the workers' time: at most jobs × the run's wall time (both workers were busy for
  // part of it), and at least the run's wall time (one worker was always busy).
  const char* stages[] = {"other",  "setup", "simulate",     "render", "capture",
                          "detect", "crop",  "encode_write", "commit"};
  double total_ms = 0.0;
  for (const char* key : {"stages_ms_per_frame", "stages_thread_cpu_ms_per_frame"}) {
    ASSERT_EQ(run[key].size(), 9u) << key;
    for (const char* stage : stages) {
      ASSERT_TRUE(run[key].contains(stage)) << key << " " << stage;
      EXPECT_GE(run[key][stage].get<double>(), 0.0) << key << " " << stage;
    }
  }
  for (const char* stage : stages) total_ms += run["stages_ms_per_frame"][stage].get<double>();
  for (const char* stage : {"setup", "simulate", "render", "capture", "encode_write", "commit"})
    EXPECT_GT(run["stages_ms_per_frame"][stage].get<double>(), 0.0) << stage;
  const double workers_s = total_ms * 6.0 / 1e3;
  EXPECT_LE(workers_s, 2.0 * wall * 1.02 + 0.01);
  EXPECT_GE(workers_s, 0.9 * wall);
}

TEST_F(BenchGenerateCommand, BadFlagsAreUsageErrorsNamingTheFlag) {
  for (const auto& [flags, flag] : std::vector<std::pair<std::string, std::string>>{
           {"--mode both", "--mode"},
           {"--preset hello", "--preset"},
           {"--frames 0", "--frames"},
           {"--jobs 0", "--jobs"},
           {"--sequences -1", "--sequences"},
           {"--png-compression 10", "--png-compression"},
           {"--preset transformations --mode robot", "--mode"}}) {
    const auto r = run_command(cli + " bench generate " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.err;
    EXPECT_NE(r.err.find(flag), std::string::npos) << flags << "\n" << r.err;
  }
}

}  // namespace
