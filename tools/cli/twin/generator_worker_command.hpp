// The generator's worker processes on the command line: `icub-twin generator-worker`, a hidden
// command that serves one worker (datasets/generator_worker.hpp), and the command line that
// starts it, for GeneratorOptions::worker_command.
#pragma once

#include <string>
#include <vector>

namespace icub::cli {

// This executable, the log level's flag and "generator-worker".
std::vector<std::string> generator_worker_command();

}  // namespace icub::cli
