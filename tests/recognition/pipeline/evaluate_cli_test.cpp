// `icub-twin evaluate` / `predict` on a tiny generated image folder: the JSON report's shape, the
// saved model, and bad flags → exit code 2 naming the flag.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using icub::testing::read_text_file;
using icub::testing::run_command;
const std::string cli = ICUB_TWIN_CLI;

// <root>/{train,test}/{horizontal,vertical}/*.png: noisy stripes.
void write_folder(const fs::path& root, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> noise(0.0f, 15.0f);
  for (const std::string name : {"horizontal", "vertical"}) {
    fs::create_directories(root / name);
    for (int i = 0; i < 4; ++i) {
      cv::Mat image(64, 64, CV_8UC1);
      const int period = 6 + i;
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          const int t = name == "horizontal" ? y : x;
          image.at<unsigned char>(y, x) =
              cv::saturate_cast<unsigned char>(((t / period) % 2 ? 200 : 50) + noise(random));
        }
      cv::imwrite((root / name / ("img" + std::to_string(i) + ".png")).string(), image);
    }
  }
}

class EvaluateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::path(::testing::TempDir()) /
                         ("evaluate_cli_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    write_folder(*root_ / "train", 1);
    write_folder(*root_ / "test", 2);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static std::string base() {
    return cli + " -q evaluate --train " + (*root_ / "train").string() + " --test " +
           (*root_ / "test").string() + " --dict-size 16 --threads 2";
  }
  static fs::path* root_;
};
fs::path* EvaluateCli::root_ = nullptr;

TEST_F(EvaluateCli, WritesTheJsonReportTheModelAndTheConfusionPicture) {
  const std::string json_path = (*root_ / "report.json").string();
  const std::string model = (*root_ / "model.icubrec").string();
  const std::string picture = (*root_ / "confusion.png").string();
  const auto result = run_command(base() + " --coder llc --levels 0,1 --power 0.5 --json " +
                                  json_path + " --model " + model + " --confusion " + picture);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("accuracy"), std::string::npos) << result.out;
  const auto report = nlohmann::json::parse(read_text_file(json_path));
  const double accuracy = report.at("accuracy").get<double>();
  EXPECT_GE(accuracy, 0.0);
  EXPECT_LE(accuracy, 1.0);
  EXPECT_EQ(report.at("n_train"), 8);
  EXPECT_EQ(report.at("n_test"), 8);
  ASSERT_TRUE(report.at("per_class").contains("horizontal"));
  ASSERT_TRUE(report.at("per_class").contains("vertical"));
  for (const char* stage : {"features", "coding", "pooling", "classify"})
    EXPECT_GE(report.at("timing_ms").at(stage).get<double>(), 0.0) << stage;
  EXPECT_EQ(report.at("options").at("coder").at("type"), "llc");
  EXPECT_EQ(report.at("options").at("pooling").at("levels"), (std::vector<int>{0, 1}));
  EXPECT_EQ(report.at("representation_dim"), 16 * 5);
  EXPECT_FALSE(cv::imread(picture).empty());

  const auto predicted = run_command(cli + " predict --model " + model + " " +
                                     (*root_ / "test" / "vertical" / "img0.png").string());
  ASSERT_EQ(predicted.exit_code, 0) << predicted.err;
  EXPECT_NE(predicted.out.find("img0.png: "), std::string::npos) << predicted.out;
  EXPECT_NE(predicted.out.find("horizontal"), std::string::npos) << predicted.out;  // top scores
}

TEST_F(EvaluateCli, BadFlagValuesAreUsageErrorsNamingTheFlag) {
  for (const auto& [flags, named] :
       std::vector<std::pair<std::string, std::string>>{{"--coder foo", "--coder"},
                                                        {"--pooling median", "--pooling"},
                                                        {"--levels 0,x", "--levels"},
                                                        {"--levels 0,9", "--levels"},
                                                        {"--power 2", "--power"},
                                                        {"--dict kmedoids", "--dict"},
                                                        {"--scales 16,abc", "--scales"},
                                                        {"--dict-size 1", "--dict-size"}}) {
    const auto result = run_command(base() + " " + flags);
    EXPECT_EQ(result.exit_code, 2) << flags << ": " << result.err;
    EXPECT_NE(result.err.find(named), std::string::npos) << flags << ": " << result.err;
  }
}

TEST_F(EvaluateCli, MissingFolderAndBadModelFileNameThePath) {
  const auto missing = run_command(cli + " evaluate --train /no/such/dir --test /no/such/dir");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/no/such/dir"), std::string::npos) << missing.err;
  const std::string bogus = (*root_ / "bogus.icubrec").string();
  std::ofstream(bogus) << "definitely not a model";
  const auto bad = run_command(cli + " predict --model " + bogus + " x.png");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(bogus), std::string::npos) << bad.err;
}

}  // namespace
