// The command line's contract: --version, --help, one-line errors, exit codes 2 (usage) / 1
// (failure).
#include <gtest/gtest.h>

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

}  // namespace
