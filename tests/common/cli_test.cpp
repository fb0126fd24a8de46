// The command line's contract: --version, --help, one-line errors, exit codes 2 (usage) / 1
// (failure).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "support/run_command.hpp"

namespace {

using icub::testing::run_command;
const std::string cli = ICUB_TWIN_CLI;

TEST(Cli, VersionPrintsTheProjectVersion) {
  const auto result = run_command(cli + " --version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("icub-twin 0."), std::string::npos) << result.out;
}

TEST(Cli, HelpListsTheSubcommands) {
  const auto result = run_command(cli + " --help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("demo"), std::string::npos) << result.out;
}

TEST(Cli, UnknownFlagIsBadUsageWithOneLine) {
  const auto result = run_command(cli + " demo --no-such-flag");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--no-such-flag"), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

TEST(Cli, MissingSubcommandIsBadUsage) {
  const auto result = run_command(cli);
  EXPECT_EQ(result.exit_code, 2);
}

// Numbers CLI11 would take silently: non-finite or huge doubles, negative or too large seeds.
// Each is refused before the command does any work, with one line naming the flag.
TEST(Cli, NumberFlagsRefuseNonFiniteHugeAndNegativeValues) {
  const std::string scenario = std::string(ICUB_TWIN_SOURCE_DIR) + "/scenarios/incremental.yaml";
  const struct {
    std::string arguments, flag, value;
  } cases[] = {
      {"render --out x.png --settle nan", "--settle", "nan"},
      {"render --out x.png --settle inf", "--settle", "inf"},
      {"render --out x.png --settle 1e400", "--settle", "1e400"},
      {"run " + scenario + " --seed -1", "--seed", "-1"},
      {"run " + scenario + " --seed 99999999999999999999", "--seed", "99999999999999999999"},
      {"evaluate --train . --test . --seed -3", "--seed", "-3"},
      {"evaluate --train . --test . --classifier.c nan", "--classifier.c", "nan"},
  };
  for (const auto& c : cases) {
    const auto result = run_command(cli + " " + c.arguments);
    SCOPED_TRACE(c.arguments + " → " + result.err);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.err.find(c.flag + ": "), std::string::npos);
    EXPECT_NE(result.err.find("'" + c.value + "'"), std::string::npos);
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1);
  }
}

}  // namespace
