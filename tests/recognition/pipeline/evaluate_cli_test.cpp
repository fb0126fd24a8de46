// `icub-twin evaluate` / `predict` on a tiny generated image folder: the JSON report's shape, the
// saved model, the dotted flags and their short aliases, and bad flags → exit code 2 naming the
// flag.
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
  static std::string folders() {
    return cli + " -q evaluate --train " + (*root_ / "train").string() + " --test " +
           (*root_ / "test").string();
  }
  static std::string base() { return folders() + " --dict-size 16 --threads 2"; }
  // The "options" of the JSON report of a run with `flags`.
  static nlohmann::json options_of(const std::string& flags, const std::string& name) {
    const std::string json_path = (*root_ / (name + ".json")).string();
    const auto result = run_command(folders() + " " + flags + " --json " + json_path);
    EXPECT_EQ(result.exit_code, 0) << flags << ": " << result.err;
    if (result.exit_code != 0) return {};
    return nlohmann::json::parse(read_text_file(json_path)).at("options");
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

TEST_F(EvaluateCli, MlcwPrintsTrainingAndTestConfidencesAndTakesGroups) {
  const std::string json_path = (*root_ / "mlcw.json").string();
  const fs::path groups = *root_ / "groups.txt";
  std::ofstream(groups) << "horizontal/img0.png a\nhorizontal/img1.png a\nhorizontal/img2.png b\n"
                        << "horizontal/img3.png c\nvertical/img0.png a\nvertical/img1.png b\n"
                        << "vertical/img2.png b\nvertical/img3.png c\n";
  const auto result = run_command(base() + " --pooling mlcw --mlcw-level 2 --groups " +
                                  groups.string() + " --json " + json_path);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("MLCW mid-level confidences, train (cross-fitted) / test: own class"),
            std::string::npos)
      << result.out;
  const auto report = nlohmann::json::parse(read_text_file(json_path));
  const auto& agreement = report.at("mlcw").at("mid_level_agreement");
  EXPECT_EQ(agreement.at("train").at("images"), 8);
  EXPECT_EQ(agreement.at("test").at("images"), 8);
  EXPECT_GT(agreement.at("test").at("cells").get<int>(), 0);

  std::ofstream(groups) << "horizontal/img0.png a\n";
  const auto incomplete = run_command(base() + " --pooling mlcw --groups " + groups.string());
  EXPECT_NE(incomplete.exit_code, 0);
  EXPECT_NE(incomplete.err.find("7 images of the folder have no group"), std::string::npos)
      << incomplete.err;
  const auto unknown = run_command(base() + " --groups sequence");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--groups"), std::string::npos) << unknown.err;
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

TEST_F(EvaluateCli, ShortFlagsAndDottedFlagsGiveTheSameOptions) {
  const nlohmann::json short_flags = options_of(
      "--dict-size 16 --coder llc --levels 0,1 --weighted --power 0.5 --threads 2", "short");
  const nlohmann::json dotted = options_of(
      "--dictionary.size 16 --coder.type llc --pooling.levels 0,1 --classifier.weighted "
      "--normalization.power 0.5 --threads 2",
      "dotted");
  EXPECT_EQ(short_flags, dotted);
  ASSERT_FALSE(dotted.is_null());
  EXPECT_EQ(dotted.at("dictionary").at("size"), 16);
  EXPECT_EQ(dotted.at("coder").at("type"), "llc");
  EXPECT_EQ(dotted.at("classifier").at("weighted"), true);
  EXPECT_EQ(dotted.at("dictionary").at("max_samples"), 1'000'000);  // untouched default
}

TEST_F(EvaluateCli, ApproximateIsTheBceAnnCoder) {
  const auto result = run_command(base() + " --approximate");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("(bce-ann, max pooling, K 16"), std::string::npos) << result.out;
  const nlohmann::json flag = options_of("--dict-size 16 --threads 2 --approximate", "ann_flag");
  const nlohmann::json type = options_of("--dict-size 16 --threads 2 --coder bce-ann", "ann_type");
  EXPECT_EQ(flag, type);
  ASSERT_FALSE(type.is_null());
  EXPECT_EQ(type.at("coder").at("type"), "bce-ann");
}

TEST_F(EvaluateCli, ErrorsNameTheFlagAsTyped) {
  for (const auto& [flags, named] : std::vector<std::pair<std::string, std::string>>{
           {"--dictionary.size 1", "--dictionary.size: must be ≥ 2, got 1"},
           {"--dict-size 1", "--dict-size: must be ≥ 2, got 1"},
           {"--coder.neighbours 0", "--coder.neighbours: must lie in [1, 64], got 0"},
           {"--dict-size 64 --dict-samples 10", "--dict-samples: must be ≥ dictionary.size (64)"},
           {"--coder.type fisher",
            "--coder.type: unknown coder 'fisher' (expected vq, sc, llc, "
            "bce or bce-ann)"},
           {"--coder llc --approximate", "--approximate: applies to the bce coder only"},
           {"--dict-size 16 --dictionary.size 16",
            "give only one of --dictionary.size and --dict-size"}}) {
    const auto result = run_command(folders() + " " + flags);
    EXPECT_EQ(result.exit_code, 2) << flags << ": " << result.err;
    EXPECT_NE(result.err.find(named), std::string::npos) << flags << ": " << result.err;
  }
}

TEST_F(EvaluateCli, HelpTeachesTheDottedFlagsTheirAliasesAndDefaults) {
  const auto help = run_command(cli + " evaluate --help");
  ASSERT_EQ(help.exit_code, 0) << help.err;
  for (const std::string text :
       {"--dictionary.size", "Dictionary atoms K (also --dict-size)", "INT=1024", "--coder.type",
        "vq | sc | llc | bce | bce-ann", "--classifier.weighted", "--pooling.grids", "--seed",
        "--approximate"})
    EXPECT_NE(help.out.find(text), std::string::npos) << text << "\n" << help.out;
}

// The same folders through another recognizer: the example plugin and the Python example, each
// taught every training image and asked every test image; the report names the recognizer.
TEST_F(EvaluateCli, AnExternalRecognizerIsEvaluatedOnTheSameFolders) {
  const std::string source = ICUB_TWIN_SOURCE_DIR;
  for (const std::string& flag :
       {std::string("--recognizer-plugin ") + ICUB_TWIN_EXAMPLE_PLUGIN,
        "--recognizer-command " + source + "/examples/recognizers/colour_histogram.py"}) {
    const std::string json_path = (*root_ / "external.json").string();
    const auto result = run_command(folders() + " " + flag + " --json " + json_path);
    ASSERT_EQ(result.exit_code, 0) << flag << ": " << result.err;
    EXPECT_NE(result.out.find("(recognizer "), std::string::npos) << result.out;
    const auto report = nlohmann::json::parse(read_text_file(json_path));
    EXPECT_EQ(report.at("n_test"), 8);
    EXPECT_FALSE(report.at("recognizer").at("name").get<std::string>().empty());
    // The stripes differ in orientation: HOG sees it; the thumbnails need not.
    if (flag.find("colour_histogram") != std::string::npos) {
      EXPECT_GE(report.at("accuracy").get<double>(), 0.75) << result.out;
    }
  }
  const auto model = run_command(folders() + " --recognizer-plugin " + ICUB_TWIN_EXAMPLE_PLUGIN +
                                 " --model " + (*root_ / "m.icubrec").string());
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_NE(model.err.find("--model"), std::string::npos) << model.err;
}

TEST_F(EvaluateCli, MissingFolderAndBadModelFileNameThePath) {
  const auto missing = run_command(cli + " evaluate --train /no/such/dir --test /no/such/dir");
  EXPECT_EQ(missing.exit_code, 2);  // a path named on the command line: bad usage
  EXPECT_NE(missing.err.find("/no/such/dir"), std::string::npos) << missing.err;
  const std::string bogus = (*root_ / "bogus.icubrec").string();
  std::ofstream(bogus) << "definitely not a model";
  const auto bad = run_command(cli + " predict --model " + bogus + " " + bogus);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(bogus), std::string::npos) << bad.err;
}

}  // namespace
