// GeneratorOptions::backgrounds (`generate --backgrounds DIR`): the photos are checked before any
// work (a missing or empty directory, a non-image file: usage errors naming them), carried by
// every planned day, and recorded in generator.json; without --scene the lab is the scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"
#include "datasets/dataset_generator.hpp"
#include "datasets/dataset_identity.hpp"

namespace icub::datasets {
namespace {

namespace fs = std::filesystem;

class GeneratorBackgrounds : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("generator_backgrounds_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "photos");
    options_.preset = DatasetPreset::hello_icubworld;
    options_.out = dir_ / "out";
    options_.frames = 2;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string error_of() {
    try {
      options_.check();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::bad_usage) << e.what();
      return e.what();
    }
    return "";
  }
  fs::path dir_;
  GeneratorOptions options_;
};

TEST_F(GeneratorBackgrounds, RefusesMissingAndEmptyDirectoriesAndOtherFiles) {
  options_.backgrounds = dir_ / "nowhere";
  EXPECT_NE(error_of().find((dir_ / "nowhere").string()), std::string::npos) << error_of();
  options_.backgrounds = dir_ / "photos";
  EXPECT_NE(error_of().find("no PNG or JPEG photo"), std::string::npos) << error_of();
  std::ofstream(dir_ / "photos" / "readme.md") << "# my photos";
  EXPECT_NE(error_of().find("readme.md"), std::string::npos) << error_of();
  fs::remove(dir_ / "photos" / "readme.md");
  std::ofstream(dir_ / "photos" / "cat.png") << "not really a PNG";
  EXPECT_NE(error_of().find("cat.png"), std::string::npos) << error_of();
}

TEST_F(GeneratorBackgrounds, EveryDayCarriesThePhotosAndTheIdentityRecordsThem) {
  ASSERT_TRUE(cv::imwrite((dir_ / "photos" / "a.png").string(),
                          cv::Mat(40, 60, CV_8UC3, cv::Scalar(0, 200, 0))));
  options_.backgrounds = dir_ / "photos";
  EXPECT_EQ(error_of(), "");
  const DatasetPlan plan = plan_dataset(options_);
  ASSERT_FALSE(plan.sequences.empty());
  for (const PlannedSequence& s : plan.sequences)
    EXPECT_EQ(s.day.backgrounds, (dir_ / "photos").string());
  const nlohmann::json with = dataset_identity(options_, plan);
  EXPECT_EQ(with["backgrounds"]["path"], (dir_ / "photos").string());
  EXPECT_TRUE(with["default_scene"].is_object());  // no --scene: the lab, by its hash
  // Another photo is another input: a resumed run would be refused, naming backgrounds.
  ASSERT_TRUE(cv::imwrite((dir_ / "photos" / "a.png").string(),
                          cv::Mat(40, 60, CV_8UC3, cv::Scalar(200, 0, 0))));
  const nlohmann::json changed = dataset_identity(options_, plan);
  const auto difference = identity_difference(with, changed);
  ASSERT_TRUE(difference.has_value());
  EXPECT_EQ(difference->rfind("backgrounds=", 0), 0u) << *difference;
  options_.backgrounds.clear();
  EXPECT_EQ(dataset_identity(options_, plan)["backgrounds"], "none");
}

}  // namespace
}  // namespace icub::datasets
