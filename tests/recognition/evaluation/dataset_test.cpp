// Image-folder datasets: deterministic order, errors naming the path.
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

}  // namespace
