// `icub-twin render` and `icub-twin bench render` end to end: PNGs written with the right formats,
// exit code 2 on bad flags, 1 with file and line on a bad scene, JSON shape of the bench.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/run_command.hpp"

namespace {

using icub::testing::run_command;

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("icub-twin-render-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }

  std::filesystem::path directory_;
};

const std::string cli = ICUB_TWIN_CLI;

TEST_F(RenderCli, WritesColourDepthAndSegmentationPngs) {
  const auto result = run_command(cli + " render --camera right --out " + path("eye.png") +
                                  " --depth " + path("depth.png") + " --segmentation " +
                                  path("seg.png") + " --width 160 --height 120 --settle 0.1");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const cv::Mat rgb = cv::imread(path("eye.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(rgb.type(), CV_8UC3);
  EXPECT_EQ(rgb.size(), cv::Size(160, 120));
  cv::Scalar mean, deviation;
  cv::meanStdDev(rgb, mean, deviation);
  EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 20.0);  // not a blank frame
  const cv::Mat depth = cv::imread(path("depth.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16U);
  // The eyes look down at the table from a few tens of centimetres: millimetres in that range.
  const double centre_mm = depth.at<uint16_t>(60, 80);
  EXPECT_GT(centre_mm, 150.0);
  EXPECT_LT(centre_mm, 1500.0);
  const cv::Mat seg = cv::imread(path("seg.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(seg.type(), CV_8UC3);
  // The listing names the table and the default scene's objects.
  EXPECT_NE(result.out.find("table"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("mug_2"), std::string::npos) << result.out;
  for (const auto& entry : std::filesystem::directory_iterator(directory_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(RenderCli, BadFlagsExitWithTwo) {
  EXPECT_EQ(run_command(cli + " render").exit_code, 2);  // --out is required
  EXPECT_EQ(run_command(cli + " render --out " + path("a.png") + " --width 100").exit_code, 2);
  const auto look = run_command(cli + " render --out " + path("a.png") + " --look-at 1,2");
  EXPECT_EQ(look.exit_code, 2);
  EXPECT_NE(look.err.find("--look-at"), std::string::npos) << look.err;
  const auto camera = run_command(cli + " render --out " + path("a.png") + " --camera nose");
  EXPECT_EQ(camera.exit_code, 2);
  EXPECT_NE(camera.err.find("left_eye"), std::string::npos) << camera.err;
  EXPECT_FALSE(std::filesystem::exists(path("a.png")));
}

TEST_F(RenderCli, BadSceneNamesFileAndLine) {
  {
    std::ofstream scene(path("bad.yaml"));
    scene << "name: bad\ntable:\n  height: 0.6\n  colour: [1, 0, 0]\n";
  }
  const auto result =
      run_command(cli + " render --scene " + path("bad.yaml") + " --out " + path("a.png"));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("bad.yaml:4: table.colour: unknown key"), std::string::npos)
      << result.err;
}

TEST_F(RenderCli, BenchWritesTheJsonContract) {
  // One object and a very short measurement keep this quick; the figures are not judged.
  {
    std::ofstream scene(path("small.yaml"));
    scene << "name: small\nobjects:\n  - {catalogue: ball_1, pose: [0.4, 0.0]}\n";
  }
  const auto result = run_command(cli + " bench render --seconds 0.05 --scene " +
                                  path("small.yaml") + " --json " + path("bench.json"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::ifstream in(path("bench.json"));
  const nlohmann::json json = nlohmann::json::parse(in);
  for (const char* group : {"rgb_fps", "rgb_depth_seg_fps"}) {
    for (const char* size : {"160x160", "320x240", "640x480"}) {
      ASSERT_TRUE(json[group].contains(size)) << group << " " << size;
      EXPECT_GT(json[group][size].get<double>(), 0.0);
    }
  }
  EXPECT_GT(json["physics_realtime_factor"].get<double>(), 0.0);
  EXPECT_EQ(json["scene"].get<std::string>(), path("small.yaml"));
}

}  // namespace
