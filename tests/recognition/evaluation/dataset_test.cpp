// Image-folder datasets: deterministic order, errors naming the path, groups of related images.
#include "recognition/dataset.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"

namespace {

namespace fs = std::filesystem;
using namespace icub::recognition;

class DatasetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("dataset_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "zebra");
    fs::create_directories(root_ / "apple");
    const cv::Mat image(20, 20, CV_8UC3, cv::Scalar(10, 200, 30));
    cv::imwrite((root_ / "zebra" / "b.png").string(), image);
    cv::imwrite((root_ / "zebra" / "a.jpg").string(), image);
    cv::imwrite((root_ / "apple" / "x.PNG").string(), image);
    std::ofstream(root_ / "apple" / "notes.txt") << "not an image";
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(DatasetTest, ClassesAndFilesAreSorted) {
  const ImageFolder folder = scan_image_folder(root_.string());
  ASSERT_EQ(folder.class_names, (std::vector<std::string>{"apple", "zebra"}));
  ASSERT_EQ(folder.items.size(), 3u);
  EXPECT_EQ(fs::path(folder.items[0].path).filename(), "x.PNG");
  EXPECT_EQ(fs::path(folder.items[1].path).filename(), "a.jpg");
  EXPECT_EQ(fs::path(folder.items[2].path).filename(), "b.png");
  EXPECT_EQ(folder.labels(), (std::vector<int>{0, 1, 1}));
  const auto images = load_images(folder, 2);
  ASSERT_EQ(images.size(), 3u);
  EXPECT_EQ(images[0].cols, 20);
}

TEST_F(DatasetTest, UnreadableImagesAreListedByPath) {
  std::ofstream(root_ / "zebra" / "broken.png") << "garbage";
  std::ofstream(root_ / "apple" / "empty.jpg");
  const ImageFolder folder = scan_image_folder(root_.string());
  try {
    load_images(folder);
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.png"), std::string::npos) << what;
    EXPECT_NE(what.find("empty.jpg"), std::string::npos) << what;
    EXPECT_NE(what.find("2 unreadable"), std::string::npos) << what;
  }
}

TEST_F(DatasetTest, MissingRootOrEmptyClassNamesThePath) {
  try {
    scan_image_folder((root_ / "nope").string());
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.file().value_or(""), (root_ / "nope").string());
  }
  fs::create_directories(root_ / "empty_class");
  try {
    scan_image_folder(root_.string());
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_EQ(e.file().value_or(""), (root_ / "empty_class").string());
  }
  fs::remove_all(root_ / "apple");
  fs::remove_all(root_ / "zebra");
  fs::remove_all(root_ / "empty_class");
  try {
    scan_image_folder(root_.string());
    FAIL() << "expected an error";
  } catch (const icub::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no class folders"), std::string::npos);
  }
}

TEST(DatasetGroups, AFileNameWithoutItsFrameNumberIsTheGroup) {
  EXPECT_EQ(group_from_file_name("Golden-Delicious_014.jpg"), "Golden-Delicious");
  EXPECT_EQ(group_from_file_name("mug1_00042.png"), "mug1");
  EXPECT_EQ(group_from_file_name("00042.png"), "");  // numbered frames: the folder is one sequence
  EXPECT_EQ(group_from_file_name("frame-7.ppm"), "frame");
  EXPECT_EQ(group_from_file_name("apple.jpg"), "apple");
}

TEST_F(DatasetTest, LayoutGroupsAreClassAndStemAndEachImageCanStandAlone) {
  const cv::Mat image(20, 20, CV_8UC3, cv::Scalar(1, 2, 3));
  for (const char* name : {"pink_001.png", "pink_002.png", "gala_001.png"})
    cv::imwrite((root_ / "apple" / name).string(), image);
  cv::imwrite((root_ / "zebra" / "pink_001.png").string(), image);
  ImageFolder folder = scan_image_folder(root_.string());
  // apple: gala_001, pink_001, pink_002, x; zebra: a, b, pink_001 (same stem, other class).
  EXPECT_EQ(folder.groups(), (std::vector<int>{0, 1, 1, 2, 3, 4, 5}));
  group_each_image(folder);
  EXPECT_EQ(folder.groups(), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
}

TEST_F(DatasetTest, AGroupFileSetsEveryGroupAndItsMistakesNameTheLine) {
  const fs::path file = root_ / "groups.txt";
  std::ofstream(file) << "# image group\n"
                      << "apple/x.PNG  one\n\nzebra/a.jpg one   # same id, other class\n"
                      << "zebra/b.png one\n";
  ImageFolder folder = scan_image_folder(root_.string());
  read_group_file(folder, file.string());
  EXPECT_EQ(folder.groups(), (std::vector<int>{0, 1, 1}));

  const auto error_of = [&](const std::string& text) {
    std::ofstream(file) << text;
    ImageFolder again = scan_image_folder(root_.string());
    try {
      read_group_file(again, file.string());
    } catch (const icub::Error& e) {
      return e.file().value_or("") + ": " + e.message();
    }
    return std::string("no error");
  };
  const std::string at2 = file.string() + ":2";
  EXPECT_EQ(error_of("apple/x.PNG a\nzebra/nope.png b\n").rfind(at2, 0), 0u);
  EXPECT_NE(error_of("apple/x.PNG a\nzebra/nope.png b\n").find("not an image"), std::string::npos);
  EXPECT_NE(error_of("apple/x.PNG a\napple/x.PNG b\n").find("listed twice"), std::string::npos);
  EXPECT_NE(error_of("apple/x.PNG\n").find("<group>"), std::string::npos);
  EXPECT_NE(error_of("apple/x.PNG a b\n").find("<group>"), std::string::npos);
  EXPECT_NE(error_of("apple/x.PNG a\n").find("2 images of the folder have no group"),
            std::string::npos);
  EXPECT_THROW(read_group_file(folder, (root_ / "missing.txt").string()), icub::Error);
}

}  // namespace
