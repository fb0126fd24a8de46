// Paths named on the command line are checked before any work starts: every output that cannot be
// written and every input that does not exist is refused at once, with exit code 2 and one line
// naming the flag, whatever the command; nothing is written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.hpp"

namespace {
namespace fs = std::filesystem;
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;
const std::string scenario = std::string(ICUB_TWIN_SOURCE_DIR) + "/scenarios/incremental.yaml";

class PathChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("icub-path-checks-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "folder");
    fs::create_directories(root_ / "images/a");
    std::ofstream(root_ / "file.txt") << "not a folder";
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string path(const std::string& relative) const { return (root_ / relative).string(); }

  // Everything under the test folder, so that a test sees whether the command wrote anything.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(root_))
      names.push_back(fs::relative(entry.path(), root_).string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path root_;
};

TEST_F(PathChecks, UnwritableOutputsAreRefusedBeforeTheWork) {
  const std::string missing = path("no-such-folder/out");
  const std::string folder = path("folder");
  const std::string under_file = path("file.txt/out");
  const struct {
    std::string arguments, flag, words;
  } cases[] = {
      {"run " + scenario + " --junit " + missing + ".xml", "--junit", "does not exist"},
      {"run " + scenario + " --video " + folder, "--video", "is a folder"},
      {"run " + scenario + " --write-baseline " + under_file, "--write-baseline", "not a folder"},
      {"run " + scenario + " --report " + under_file, "--report", "is not a folder"},
      {"run " + scenario + " --report " + path("file.txt"), "--report", "is not a folder"},
      {"demo --report " + path("file.txt"), "--report", "is not a folder"},
      {"demo --video " + missing + ".mp4", "--video", "does not exist"},
      {"evaluate --train " + folder + " --test " + folder + " --model " + missing, "--model",
       "does not exist"},
      {"evaluate --train " + folder + " --test " + folder + " --json " + folder, "--json",
       "is a folder"},
      {"evaluate --train " + folder + " --test " + folder + " --confusion " + under_file,
       "--confusion", "not a folder"},
      {"compare --train " + folder + " --test " + folder + " --table " + missing, "--table",
       "does not exist"},
      {"sweep --train " + folder + " --test " + folder + " --plot " + folder, "--plot",
       "is a folder"},
      {"stability --images " + folder + " --json " + missing, "--json", "does not exist"},
      {"render --out " + folder, "--out", "is a folder"},
      {"render --out " + path("x.png") + " --depth " + missing, "--depth", "does not exist"},
      {"objects --sheet " + folder, "--sheet", "is a folder"},
      {"generate --preset hello-icubworld --out " + path("file.txt"), "--out", "is not a folder"},
      {"bench render --json " + missing, "--json", "does not exist"},
  };
  for (const auto& c : cases) {
    const auto before = listing();
    const auto result = run_command(cli + " " + c.arguments);
    SCOPED_TRACE(c.arguments + " → " + result.err);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.err.find(c.flag), std::string::npos);
    EXPECT_NE(result.err.find(c.words), std::string::npos);
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1);
    EXPECT_EQ(result.out, "");  // refused before the work: nothing ran, nothing was printed
    EXPECT_EQ(listing(), before);
  }
}

// The same failure gives the same exit code in every command: a named input that is missing is
// bad usage (2), never a late failure (1).
TEST_F(PathChecks, MissingInputsAreBadUsageInEveryCommand) {
  const std::string missing_file = path("missing.yaml");
  const std::string missing_folder = path("missing");
  const struct {
    std::string arguments, words;
  } cases[] = {
      {"run " + missing_file, "no such file"},
      {"demo --scenario " + missing_file, "no such file"},
      {"render --out " + path("x.png") + " --scene " + missing_file, "no such file"},
      {"generate --preset hello-icubworld --out " + path("d") + " --scene " + missing_file,
       "no such file"},
      {"objects --catalogue " + missing_file, "no such file"},
      {"predict --model " + missing_file + " " + path("file.txt"), "no such file"},
      {"predict --model " + path("file.txt") + " " + missing_file, "no such file"},
      {"run " + scenario + " --baseline " + missing_file, "no such file"},
      {"evaluate --train " + missing_folder + " --test " + path("folder"), "no such folder"},
      {"stability --images " + path("file.txt"), "is not a folder"},
      {"dataset verify " + missing_folder, "no such folder"},
  };
  for (const auto& c : cases) {
    const auto result = run_command(cli + " " + c.arguments);
    SCOPED_TRACE(c.arguments + " → " + result.err);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.err.find(c.words), std::string::npos);
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1);
  }
}

// A malformed baseline is read before the scenario runs, and the JSON library's message comes in
// our words: position and reason, not the library's exception tag.
TEST_F(PathChecks, AMalformedBaselineIsRefusedBeforeTheRunInOurWords) {
  std::ofstream(path("baseline.json")) << "{\"metrics\": [1, 2,";
  const auto result =
      run_command(cli + " run " + scenario + " --baseline " + path("baseline.json"));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("baseline.json: not valid JSON: line 1, column "), std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("json.exception"), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_EQ(result.out.find("criteria"), std::string::npos) << result.out;
}

// A damaged image is refused in our words before it is decoded: no decoder line on stderr.
TEST_F(PathChecks, ADamagedImageIsOneLineInOurWords) {
  const std::string image = path("images/a/broken.png");
  {
    std::ofstream out(image, std::ios::binary);
    out << std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\0\x10", 20);  // cut in IHDR
  }
  const auto result =
      run_command(cli + " -q evaluate --train " + path("images") + " --test " + path("images"));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("broken.png: the PNG is truncated"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("libpng"), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

}  // namespace
