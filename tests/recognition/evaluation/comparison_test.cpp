// The method comparison and the dictionary sweep on a tiny synthetic two-class folder (vertical
// vs horizontal stripes): every row present with its size, accuracies high, JSON/Markdown shape,
// the sweep plot written; and the CLI's usage errors.
#include "recognition/comparison.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "common/error.hpp"
#include "recognition/mlcw_pooler.hpp"
#include "support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using namespace icub::recognition;

// <root>/{horizontal,vertical}/NN.png, 64 × 64 grey stripes with random period, phase and noise.
void write_stripes(const fs::path& root, int per_class, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> period(6, 12), phase(0, 11);
  std::normal_distribution<float> noise(0.0f, 12.0f);
  for (const std::string name : {"horizontal", "vertical"}) {
    fs::create_directories(root / name);
    for (int i = 0; i < per_class; ++i) {
      cv::Mat image(64, 64, CV_8UC1);
      const int p = period(random), o = phase(random);
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          const int t = name == "vertical" ? x : y;
          const float v = ((t + o) / (p / 2)) % 2 == 0 ? 60.0f : 190.0f;
          image.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(v + noise(random));
        }
      cv::imwrite((root / name / (std::to_string(i) + ".png")).string(), image);
    }
  }
}

class ComparisonTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("icub_comparison_" + std::to_string(::getpid()));
    write_stripes(root_ / "train", 8, 1);
    write_stripes(root_ / "test", 6, 2);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static ComparisonOptions small_options() {
    ComparisonOptions options;
    options.dictionary.size = 16;
    options.dictionary.max_samples = 5000;
    options.pooling.mwl_clusters = 4;
    options.pooling.mlcw_level = 2;
    options.pooling.mlcw_folds = 2;
    options.threads = 2;
    return options;
  }
  static fs::path root_;
};
fs::path ComparisonTest::root_;

TEST(ComparisonMethods, FollowThePaperTables) {
  const auto methods = paper_comparison_methods();
  ASSERT_EQ(methods.size(), 10u);
  int coding = 0, pooling = 0, combined = 0, flat = 0;
  for (const auto& m : methods) {
    coding += m.group == "coding" && m.pooling == PoolingType::max ? 1 : 0;
    pooling += m.group == "pooling" && m.coder == CoderType::llc ? 1 : 0;
    combined += m.group == "combined" && m.coder == CoderType::bce && m.pooling == PoolingType::mlcw
                    ? 1
                    : 0;
    flat +=
        m.group == "no pyramid" && (m.levels == std::vector<int>{0} || m.levels.empty()) ? 1 : 0;
  }
  EXPECT_EQ(coding, 4);
  EXPECT_EQ(pooling, 2);  // mwl and mlcw; llc + max is the coding table's row
  EXPECT_EQ(combined, 1);
  EXPECT_EQ(flat, 3);
}

TEST(ComparisonMethods, MethodsAreParsedFromTheirNames) {
  EXPECT_EQ(parse_methods("paper").size(), 10u);
  const auto lift = parse_methods("lift");
  ASSERT_EQ(lift.size(), 4u);
  EXPECT_EQ(lift[1].coder, CoderType::llc);
  EXPECT_EQ(lift[1].pooling, PoolingType::mlcw);
  EXPECT_EQ(lift[3].coder, CoderType::bce);
  EXPECT_EQ(lift[3].group, "combined");
  const auto listed = parse_methods("vq+max,llc+mlcw-fsr");
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].group, "coding");
  EXPECT_EQ(listed[0].levels, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(listed[1].levels.empty());
  for (const char* bad :
       {"llc", "llc+max,", "foo+max", "llc+sum", "", "llc+mlcw@level", "llc+mlcw@=3"})
    EXPECT_THROW(parse_methods(bad), icub::Error) << bad;
}

TEST(ComparisonMethods, ARowsOwnSettingsChangeOnlyItsPooling) {
  const auto rows = parse_methods("llc+max,llc+mlcw@mlcw_level=3@groups=image");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].pooling, PoolingType::mlcw);
  EXPECT_EQ(rows[1].pooling_name(), "mlcw @mlcw_level=3@groups=image");
  EXPECT_TRUE(rows[1].single_image_groups());
  EXPECT_FALSE(rows[0].single_image_groups());
  PoolingOptions shared;
  shared.mlcw_level = 4;
  shared.mlcw_c = 2;
  const PoolingOptions own = rows[1].pooling_options(shared);
  EXPECT_EQ(own.type, PoolingType::mlcw);
  EXPECT_EQ(own.mlcw_level, 3);
  EXPECT_EQ(own.mlcw_c, 2);
  EXPECT_EQ(rows[0].pooling_options(shared).mlcw_level, 4);
  for (const char* bad : {"llc+mlcw@nope=1", "llc+mlcw@groups=sequence", "llc+mlcw@type=max",
                          "llc+mlcw@mlcw_level=x"}) {
    ComparisonOptions options;
    options.methods = parse_methods(bad);
    EXPECT_THROW(options.check(), icub::Error) << bad;
  }
}

TEST_F(ComparisonTest, EveryRowWithItsSizeAndAnAccuracy) {
  const ComparisonOptions options = small_options();
  const ComparisonReport report =
      run_comparison(scan_image_folder((root_ / "train").string()),
                     scan_image_folder((root_ / "test").string()), options);
  ASSERT_EQ(report.rows.size(), 10u);
  EXPECT_EQ(report.n_train, 16);
  EXPECT_EQ(report.n_test, 12);
  const int K = 16;
  for (const auto& row : report.rows) {
    SCOPED_TRACE(to_string(row.method.coder) + " + " + to_string(row.method.pooling));
    EXPECT_GE(row.accuracy, 0.75);  // stripes are easy; chance is 0.5
    EXPECT_GT(row.times.coding_ms, 0.0);
    EXPECT_GT(row.times.pooling_ms, 0.0);
    const int S = row.method.levels == std::vector<int>{0} ? 1 : 21;
    int expected = 0;
    if (row.method.pooling == PoolingType::max) expected = K * S;
    if (row.method.pooling == PoolingType::mwl) expected = K * S * 4;
    if (row.method.pooling == PoolingType::mlcw) expected = K * (21 + 2);
    if (row.method.pooling == PoolingType::mlcw_fsr) expected = K * 2;
    EXPECT_EQ(row.representation_dim, expected);
  }
  const nlohmann::json json = to_json(report, true);
  ASSERT_EQ(json.at("rows").size(), 10u);
  const auto& row = json.at("rows").at(5);
  EXPECT_EQ(row.at("pooling"), "mlcw");
  EXPECT_EQ(row.at("coder"), "llc");
  EXPECT_EQ(row.at("levels"), nlohmann::json({0, 1, 2}));
  for (const char* key : {"features", "coding", "pooling", "classify", "fit"})
    EXPECT_TRUE(row.at("timing_ms").contains(key)) << key;
  EXPECT_DOUBLE_EQ(row.at("details").at("spatial_weight_dS").get<double>(), 0.5);
  // Training (cross-fitted) and test images' mid-level confidences, side by side.
  for (const char* set : {"train", "test"}) {
    const auto& agreement = row.at("details").at("mid_level_agreement").at(set);
    EXPECT_GT(agreement.at("cells").get<int>(), 0) << set;
    EXPECT_GE(agreement.at("own").get<double>(), 0.0) << set;
    EXPECT_LE(agreement.at("own").get<double>(), 1.0) << set;
  }
  EXPECT_TRUE(row.contains("mean_ap"));
  EXPECT_FALSE(to_json(report, false).at("rows").at(0).contains("mean_ap"));
  const std::string table = to_markdown(report, true);
  EXPECT_NE(table.find("| no pyramid | llc | mlcw-fsr | - |"), std::string::npos) << table;
  EXPECT_NE(table.find("mAP (%)"), std::string::npos);
}

TEST_F(ComparisonTest, SweepReportsEveryCoderAndSizeAndPlots) {
  const SweepReport report = run_dictionary_sweep(
      scan_image_folder((root_ / "train").string()), scan_image_folder((root_ / "test").string()),
      {8, 16}, {CoderType::vq, CoderType::bce}, small_options());
  ASSERT_EQ(report.points.size(), 4u);
  for (const auto& p : report.points) {
    EXPECT_GE(p.accuracy, 0.75);
    EXPECT_GT(p.coding_ms, 0.0);
  }
  EXPECT_EQ(report.points[1].dictionary_size, 8);
  EXPECT_EQ(report.points[1].coder, CoderType::bce);
  const std::string plot = (root_ / "sweep.png").string();
  write_sweep_plot(report, plot);
  const cv::Mat image = cv::imread(plot);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 1040);
  EXPECT_LT(cv::mean(image)[0], 254.0);  // something was drawn on the white canvas
  EXPECT_THROW(write_sweep_plot(report, (root_ / "missing" / "x.png").string()), icub::Error);
}

// The pipeline re-encodes its training images after fitting the pooler: MLCW must recognise
// them (cross-fitting), and a saved and loaded pipeline must predict alike.
TEST_F(ComparisonTest, PipelineWithMlcwCrossFitsItsTrainingImages) {
  const ImageFolder train = scan_image_folder((root_ / "train").string());
  const std::vector<cv::Mat> images = load_images(train);
  PipelineOptions options;
  options.dictionary.size = 16;
  options.dictionary.max_samples = 5000;
  options.pooling.type = PoolingType::mlcw;
  options.pooling.mlcw_level = 2;
  options.pooling.mlcw_folds = 2;
  options.pooling.combine = PoolingCombine::mkl;
  Pipeline pipeline(options);
  pipeline.fit(images, train.labels(), train.class_names);
  EXPECT_EQ(pipeline.representation_dimension(), 16 * (21 + 2));
  const auto& mlcw = dynamic_cast<const MlcwPooler&>(pipeline.pooler());
  const auto coder = make_coder(options.coder, std::make_shared<Dictionary>(pipeline.dictionary()));
  const DenseSift sift(options.sift);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const Descriptors d = sift.compute(images[i]);
    const EncodedImage e{coder->encode(d.values), d.keypoints, d.image_width, d.image_height};
    EXPECT_EQ(mlcw.training_fold_of(e), mlcw.training_folds()[i]) << "image " << i;
  }
  const ImageFolder test = scan_image_folder((root_ / "test").string());
  const std::vector<cv::Mat> test_images = load_images(test);
  const std::string path = (root_ / "mlcw.icubrec").string();
  pipeline.save(path);
  const Pipeline again = Pipeline::load(path);
  for (std::size_t i = 0; i < test_images.size(); ++i)
    EXPECT_TRUE(
        again.predict(test_images[i]).scores.isApprox(pipeline.predict(test_images[i]).scores));
  EXPECT_DOUBLE_EQ(dynamic_cast<const MlcwPooler&>(again.pooler()).spatial_weight(),
                   mlcw.spatial_weight());
}

TEST_F(ComparisonTest, CliRejectsBadValuesWithUsageErrors) {
  const std::string base = std::string(ICUB_TWIN_CLI) + " compare --train " +
                           (root_ / "train").string() + " --test " + (root_ / "test").string();
  const auto combine = icub::testing::run_command(base + " --combine sum");
  EXPECT_EQ(combine.exit_code, 2);
  EXPECT_NE(combine.err.find("--combine"), std::string::npos) << combine.err;
  const auto sweep = icub::testing::run_command(std::string(ICUB_TWIN_CLI) + " sweep --train " +
                                                (root_ / "train").string() + " --test " +
                                                (root_ / "test").string() + " --dict-sizes 8,x");
  EXPECT_EQ(sweep.exit_code, 2);
  EXPECT_NE(sweep.err.find("--dict-sizes"), std::string::npos) << sweep.err;
}

TEST_F(ComparisonTest, CliWritesJsonAndTable) {
  const fs::path json = root_ / "compare.json", table = root_ / "compare.md";
  const auto result = icub::testing::run_command(
      std::string(ICUB_TWIN_CLI) + " compare --train " + (root_ / "train").string() + " --test " +
      (root_ / "test").string() +
      " --dict-size 16 --dict-samples 5000 --mwl-clusters 4 --mlcw-level 2 --map --json " +
      json.string() + " --table " + table.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(json));
  EXPECT_TRUE(fs::exists(table));
  EXPECT_NE(result.out.find("| combined | bce | mlcw |"), std::string::npos);
}

TEST_F(ComparisonTest, TheLiftRowsGroupsAndTheirMistakes) {
  const std::string base = std::string(ICUB_TWIN_CLI) + " -q compare --train " +
                           (root_ / "train").string() + " --test " + (root_ / "test").string() +
                           " --dict-size 16 --dict-samples 5000 --mlcw-level 2";
  const auto lift = icub::testing::run_command(base + " --methods lift --groups image");
  const auto rows = icub::testing::run_command(
      base + " --methods llc+max,llc+mlcw,llc+mlcw@groups=image@mlcw_c=10");
  ASSERT_EQ(rows.exit_code, 0) << rows.err;
  EXPECT_NE(rows.out.find("| llc | mlcw @groups=image@mlcw_c=10 | 0,1,2 |"), std::string::npos)
      << rows.out;
  ASSERT_EQ(lift.exit_code, 0) << lift.err;
  EXPECT_NE(lift.out.find("| combined | bce | mlcw |"), std::string::npos) << lift.out;
  EXPECT_EQ(lift.out.find("| coding | vq |"), std::string::npos) << lift.out;
  EXPECT_NE(lift.out.find("MLCW mid-level confidences, train (cross-fitted) / test"),
            std::string::npos)
      << lift.out;
  const auto methods = icub::testing::run_command(base + " --methods llc");
  EXPECT_EQ(methods.exit_code, 2);
  EXPECT_NE(methods.err.find("--methods"), std::string::npos) << methods.err;
  const auto groups = icub::testing::run_command(base + " --groups nowhere.txt");
  EXPECT_EQ(groups.exit_code, 2);
  EXPECT_NE(groups.err.find("--groups"), std::string::npos) << groups.err;
}

// Repeated comparisons: mean ± sample standard deviation per row, and the paired per-seed lift of
// a pooling over max pooling with the same coder and levels (a lift that varies less than the
// accuracies do is told apart from noise).
TEST(AccuracySpread, MeansDeviationsAndPairedLiftsOverMaxPooling) {
  const auto report = [](double llc_max, double llc_mlcw, double vq_max) {
    ComparisonReport r;
    MethodResult a, b, c;
    a.method = {"coding", CoderType::llc, PoolingType::max, {0, 1, 2}};
    b.method = {"pooling", CoderType::llc, PoolingType::mlcw, {0, 1, 2}};
    c.method = {"coding", CoderType::vq, PoolingType::max, {0, 1, 2}};
    a.accuracy = llc_max;
    b.accuracy = llc_mlcw;
    c.accuracy = vq_max;
    r.rows = {a, b, c};
    return r;
  };
  const auto spread =
      accuracy_spread({report(0.60, 0.65, 0.5), report(0.70, 0.74, 0.5), report(0.80, 0.86, 0.5)});
  ASSERT_EQ(spread.size(), 3u);
  EXPECT_NEAR(spread[0].mean, 0.70, 1e-12);
  EXPECT_NEAR(spread[0].std, 0.10, 1e-12);        // sample standard deviation
  EXPECT_FALSE(spread[0].lift_mean.has_value());  // max pooling is the reference itself
  ASSERT_TRUE(spread[1].lift_mean.has_value());
  EXPECT_EQ(spread[1].reference, "llc + max");
  EXPECT_NEAR(*spread[1].lift_mean, 0.05, 1e-12);  // lifts 0.05, 0.04, 0.06
  EXPECT_NEAR(*spread[1].lift_std, 0.01, 1e-12);
  EXPECT_NEAR(spread[2].std, 0.0, 1e-12);
  const std::string table = to_markdown(spread, 3);
  EXPECT_NE(
      table.find("| pooling | llc | mlcw | 0,1,2 | 75.0 ± 10.5 | +5.0 ± 1.0 over llc + max |"),
      std::string::npos)
      << table;
  ComparisonReport shorter = report(0.6, 0.6, 0.6);
  shorter.rows.pop_back();
  EXPECT_THROW(accuracy_spread({report(0.6, 0.6, 0.6), shorter}), icub::Error);
}

TEST_F(ComparisonTest, SeveralSeedsGiveTheSpreadTable) {
  const fs::path json = root_ / "compare-seeds.json";
  const auto result = icub::testing::run_command(
      std::string(ICUB_TWIN_CLI) + " -q compare --train " + (root_ / "train").string() +
      " --test " + (root_ / "test").string() +
      " --dict-size 16 --dict-samples 5000 --mwl-clusters 4 --seeds 2 --json " + json.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("Accuracy over 2 seeds"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("over llc + max |"), std::string::npos) << result.out;
  const auto report = nlohmann::json::parse(icub::testing::read_text_file(json.string()));
  EXPECT_EQ(report.at("reports").size(), 2u);
  EXPECT_EQ(report.at("spread").size(), report.at("reports")[0].at("rows").size());
}

// Several --train/--test pairs (twin sets of several generation seeds) are summarised as seeds.
TEST_F(ComparisonTest, SeveralFolderPairsGiveTheSpreadTable) {
  const std::string train = (root_ / "train").string(), test = (root_ / "test").string();
  const fs::path json = root_ / "compare-pairs.json";
  const std::string base = std::string(ICUB_TWIN_CLI) +
                           " -q compare --dict-size 16 --dict-samples 5000 --mlcw-level 2 "
                           "--methods llc+max,llc+mlcw";
  const auto result =
      icub::testing::run_command(base + " --train " + train + " --test " + test + " --train " +
                                 test + " --test " + train + " --seed 5 --json " + json.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("Accuracy over 2 seeds"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("- seed 6, llc + mlcw"), std::string::npos) << result.out;
  const auto report = nlohmann::json::parse(icub::testing::read_text_file(json.string()));
  ASSERT_EQ(report.at("reports").size(), 2u);
  EXPECT_EQ(report.at("reports")[0].at("n_train"), 16);  // the first pair: train → test
  EXPECT_EQ(report.at("reports")[1].at("n_train"), 12);  // the second: test → train
  const auto unpaired = icub::testing::run_command(base + " --train " + train + " --test " + test +
                                                   " --train " + test);
  EXPECT_EQ(unpaired.exit_code, 2);
  EXPECT_NE(unpaired.err.find("one --test per --train"), std::string::npos) << unpaired.err;
}

// Another recognizer on the same folders is one more row of the same table.
TEST_F(ComparisonTest, AnExternalRecognizerIsOneMoreRow) {
  const fs::path json = root_ / "compare-external.json";
  const auto result = icub::testing::run_command(
      std::string(ICUB_TWIN_CLI) + " compare --train " + (root_ / "train").string() + " --test " +
      (root_ / "test").string() + " --dict-size 16 --dict-samples 5000 --mwl-clusters 4 " +
      "--recognizer-plugin " + ICUB_TWIN_EXAMPLE_PLUGIN + " --json " + json.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("| external | tiny-image (plugin example) 1.0 | — | — |"),
            std::string::npos)
      << result.out;
  const auto report = nlohmann::json::parse(icub::testing::read_text_file(json.string()));
  const auto& last = report.at("rows").back();
  EXPECT_EQ(last.at("group"), "external");
  EXPECT_GE(last.at("accuracy").get<double>(), 0.0);
}

}  // namespace
