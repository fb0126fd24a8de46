// `icub-twin stability`: JSON shape, the plot, and errors that name the bad flag or file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using icub::testing::run_command;

class StabilityCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("icub-stability-cli-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root_ / "images" / "nested");
    std::mt19937 generator(3);
    std::uniform_int_distribution<int> value(0, 255);
    for (const char* name : {"images/a.png", "images/nested/b.jpg"}) {
      cv::Mat image(48, 56, CV_8UC3);
      for (int i = 0; i < image.rows * image.cols * 3; ++i) image.data[i] = value(generator);
      cv::imwrite((root_ / name).string(), image);
    }
    std::ofstream(root_ / "images" / "notes.txt") << "not an image, ignored";
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string cli(const std::string& arguments) const {
    return std::string(ICUB_TWIN_CLI) + " " + arguments;
  }

  fs::path root_;
};

TEST_F(StabilityCommand, WritesJsonAndPlot) {
  const fs::path json = root_ / "out.json";
  const fs::path plot = root_ / "out.png";
  const auto result = run_command(cli("stability --images " + (root_ / "images").string() +
                                      " --dict-size 16 --coders vq,bce,llc,sc --json " +
                                      json.string() + " --plot " + plot.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto j = nlohmann::json::parse(icub::testing::read_text_file(json.string()));
  ASSERT_TRUE(j.contains("coders"));
  EXPECT_EQ(j["coders"].size(), 4u);
  for (const char* coder : {"vq", "sc", "llc", "bce"}) {
    ASSERT_TRUE(j["coders"].contains(coder)) << coder;
    const double msd = j["coders"][coder]["msd"];
    const double overlap = j["coders"][coder]["support_overlap"];
    EXPECT_GT(msd, 0.0);
    EXPECT_GE(overlap, 0.0);
    EXPECT_LE(overlap, 1.0);
  }
  EXPECT_EQ(j["images"], 2);
  const cv::Mat picture = cv::imread(plot.string());
  EXPECT_FALSE(picture.empty());
  EXPECT_GT(picture.cols, 100);
  EXPECT_NE(result.out.find("bce: msd"), std::string::npos) << result.out;
}

TEST_F(StabilityCommand, ZeroShiftIsPerfectlyStable) {
  const fs::path json = root_ / "zero.json";
  const auto result =
      run_command(cli("stability --images " + (root_ / "images").string() +
                      " --dict-size 8 --coders bce --shift 0 --json " + json.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto j = nlohmann::json::parse(icub::testing::read_text_file(json.string()));
  EXPECT_EQ(j["coders"]["bce"]["msd"], 0.0);
  EXPECT_EQ(j["coders"]["bce"]["support_overlap"], 1.0);
}

TEST_F(StabilityCommand, BadUsageIsExitCodeTwo) {
  const std::string images = (root_ / "images").string();
  auto result = run_command(cli("stability"));
  EXPECT_EQ(result.exit_code, 2);
  result = run_command(cli("stability --images " + (root_ / "missing").string()));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--images"), std::string::npos) << result.err;
  fs::create_directories(root_ / "empty");
  result = run_command(cli("stability --images " + (root_ / "empty").string()));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("no images"), std::string::npos) << result.err;
  result = run_command(cli("stability --images " + images + " --coders vq,fisher"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("fisher"), std::string::npos) << result.err;
  result = run_command(cli("stability --images " + images + " --shift -1"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--shift"), std::string::npos) << result.err;
}

TEST_F(StabilityCommand, UnreadableImageIsNamed) {
  const fs::path broken = root_ / "images" / "broken.png";
  std::ofstream(broken) << "this is not a PNG";
  const fs::path json = root_ / "never.json";
  const auto result = run_command(
      cli("stability --images " + (root_ / "images").string() + " --json " + json.string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find(broken.string()), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(json));
}

}  // namespace
