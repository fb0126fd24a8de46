// `icub-twin rehearse`'s bad usage is refused before the twin starts, in one line: a live-view
// address that is not IPv4:PORT, an address that is not this machine's, a mode that has no
// teacher, a scenario of another mode, a speed out of range.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "support/run_command.hpp"

namespace {
using icub::testing::run_command;

const std::string cli = ICUB_TWIN_CLI;
const std::string shipped = std::string(ICUB_TWIN_SOURCE_DIR) + "/scenarios/";

struct Case {
  std::string arguments;
  int exit_code;
  std::string words;
};

TEST(RehearseCommand, BadUsageIsOneLineBeforeTheTwinStarts) {
  const Case cases[] = {
      {"--serve localhost:8080", 2, "'localhost:8080' is not IPv4:PORT or PORT"},
      {"--serve 127.0.0.1:99999", 2, "port 99999 is above 65535"},
      // 192.0.2.0/24 is reserved for documentation: never an address of this machine.
      {"--serve 192.0.2.1:8080", 1, "cannot listen on 192.0.2.1:8080"},
      {"--mode stability", 2, "'stability' is not table-top, human or robot"},
      {"--mode human --scenario " + shipped + "table-top.yaml", 2,
       "is a table-top-mode scenario; give --mode table-top to rehearse it"},
      {"--speed -1", 2, "must lie in [0, 100]"},
      {"--live-fps 0", 2, "must lie in (0, 60]"},
  };
  for (const Case& c : cases) {
    const auto result = run_command(cli + " rehearse " + c.arguments + " < /dev/null");
    EXPECT_EQ(result.exit_code, c.exit_code) << c.arguments << ": " << result.err;
    EXPECT_NE(result.err.find(c.words), std::string::npos) << c.arguments << ": " << result.err;
    EXPECT_EQ(result.out.find("rehearse: "), std::string::npos)
        << c.arguments << ": the session started";
  }
}

// A second rehearsal cannot take a port the first one serves; the first is unaffected.
TEST(RehearseCommand, APortInUseIsRefused) {
  const std::string base = "/tmp/icub-rehearse-port-" + std::to_string(::getpid());
  const std::string log = base + ".txt", fifo = base + ".fifo";
  // The first rehearsal reads its commands from a FIFO the shell holds open, and quits when told.
  const auto second = run_command(
      "(rm -f " + fifo + "; mkfifo " + fifo + "; " + cli +
      " rehearse --speed 0 --serve 127.0.0.1:0 < " + fifo + " > " + log + " & pid=$!; exec 3> " +
      fifo + "; for i in $(seq 1 50); do grep -q 'live view' " + log +
      " && break; sleep 1; done; "
      "port=$(sed -n 's|live view: http://127.0.0.1:\\([0-9]*\\)/|\\1|p' " +
      log + "); " + cli + " rehearse --serve 127.0.0.1:$port < /dev/null; echo exit=$?; " +
      "echo quit >&3; wait $pid; echo first=$?; rm -f " + fifo + ")");
  std::remove(log.c_str());
  EXPECT_NE(second.err.find("cannot listen on 127.0.0.1:"), std::string::npos) << second.err;
  EXPECT_NE(second.out.find("exit=1\nfirst=0"), std::string::npos) << second.out;
}

}  // namespace
