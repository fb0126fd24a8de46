// `icub-twin generate --backgrounds DIR`: a missing directory or a non-image file in it is a
// usage error (exit 2) naming it; a directory of photos is accepted (--dry-run writes nothing).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "support/run_command.hpp"

namespace {
namespace fs = std::filesystem;
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;

TEST(GenerateBackgrounds, TheFlagChecksThePhotosFirst) {
  const fs::path dir =
      fs::temp_directory_path() / ("icub-generate-backgrounds-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "photos");
  const std::string base =
      cli + " generate --preset hello-icubworld --dry-run --out " + (dir / "out").string();
  const auto missing = run_command(base + " --backgrounds " + (dir / "nowhere").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find((dir / "nowhere").string()), std::string::npos) << missing.err;
  const auto empty = run_command(base + " --backgrounds " + (dir / "photos").string());
  EXPECT_EQ(empty.exit_code, 2) << empty.err;
  EXPECT_NE(empty.err.find("no PNG or JPEG photo"), std::string::npos) << empty.err;
  std::ofstream(dir / "photos" / "list.txt") << "a.png";
  const auto other = run_command(base + " --backgrounds " + (dir / "photos").string());
  EXPECT_EQ(other.exit_code, 2) << other.err;
  EXPECT_NE(other.err.find("list.txt"), std::string::npos) << other.err;
  fs::remove(dir / "photos" / "list.txt");
  ASSERT_TRUE(cv::imwrite((dir / "photos" / "a.jpg").string(),
                          cv::Mat(60, 80, CV_8UC3, cv::Scalar(10, 120, 200))));
  const auto fine = run_command(base + " --backgrounds " + (dir / "photos").string());
  EXPECT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto help = run_command(cli + " generate --help");
  EXPECT_NE(help.out.find("--backgrounds"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
