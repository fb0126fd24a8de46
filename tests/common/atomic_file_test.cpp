// Atomic writes: content lands under the final name only when complete; failures name the path
// and the OS reason and leave no temporary behind.
#include "common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "common/error.hpp"

namespace icub::sim {
namespace {
namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("icub-atomic-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }
  std::size_t entries() const {
    return std::size_t(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesTheContentAndLeavesOnlyTheFinalFile) {
  write_file_atomically(dir_ / "a.txt", std::string_view("hello\n"));
  EXPECT_EQ(read(dir_ / "a.txt"), "hello\n");
  write_file_atomically(dir_ / "a.txt", std::string_view("replaced"));
  EXPECT_EQ(read(dir_ / "a.txt"), "replaced");
  EXPECT_EQ(entries(), 1u);
  EXPECT_EQ(fs::status(dir_ / "a.txt").permissions() & fs::perms::others_read,
            fs::perms::others_read);
}

TEST_F(AtomicFile, UncommittedWriterLeavesNothing) {
  {
    AtomicFileWriter writer(dir_ / "b.txt");
    writer.write(std::string_view("partial"));
    EXPECT_TRUE(fs::exists(writer.temporary_path()));
    EXPECT_FALSE(fs::exists(dir_ / "b.txt"));
  }
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, ParentThatIsAFileIsAnErrorNamingThePathAndReason) {
  write_file_atomically(dir_ / "plain", std::string_view("x"));
  const fs::path target = dir_ / "plain" / "c.txt";
  try {
    write_file_atomically(target, std::string_view("data"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), target.string());
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(), 1u);  // only "plain"
}

TEST_F(AtomicFile, ReadOnlyDirectoryIsAnError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  try {
    write_file_atomically(dir_ / "d.txt", std::string_view("data"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_EQ(entries(), 0u);
}

// A write that fails half-way (here: the file-size limit, EFBIG, standing in for a full disk)
// removes the temporary and names the path and the reason.
TEST_F(AtomicFile, FailureHalfWayRemovesTheTemporary) {
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string what;
  try {
    write_file_atomically(dir_ / "big.bin", std::string(100000, 'x'));
  } catch (const Error& e) {
    what = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(what.find("File too large"), std::string::npos) << what;
  EXPECT_NE(what.find((dir_ / "big.bin").string()), std::string::npos) << what;
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, ImagesRoundTripAsPngAndJpeg) {
  cv::Mat image(24, 32, CV_8UC3);
  cv::randu(image, 0, 255);
  write_image_atomically(dir_ / "i.png", image);
  const cv::Mat png = cv::imread((dir_ / "i.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::norm(png, image, cv::NORM_INF), 0.0);
  cv::Mat smooth(48, 64, CV_8UC3, cv::Scalar(40, 120, 200));
  write_image_atomically(dir_ / "i.JPG", smooth);
  const cv::Mat jpeg = cv::imread((dir_ / "i.JPG").string());
  EXPECT_LT(cv::norm(jpeg, smooth, cv::NORM_INF), 6.0);
  EXPECT_EQ(encode_image(image, ImageFormat::png), encode_image(image, ImageFormat::png));
  EXPECT_THROW(write_image_atomically(dir_ / "i.bmp", image), Error);
  EXPECT_THROW(write_image_atomically(dir_ / "e.png", cv::Mat()), Error);
  ImageWriteOptions bad;
  bad.jpeg_quality = 101;
  EXPECT_THROW(bad.check(), Error);
  EXPECT_EQ(entries(), 2u);
}

}  // namespace
}  // namespace icub::sim
