// A generator worker process: the other end of GeneratorOptions::worker_command. The parent
// (generate_dataset with jobs > 1) starts the command with a stream socket on file descriptor
// kGeneratorWorkerFd and stdout sent to stderr (stray library prints never mix with the
// protocol), then talks in lines:
//   parent → worker: the run's options as one JSON line, then one plan position per line (the
//                    sequence to generate); closing its side means "no more" (or, in the middle
//                    of a sequence, "stop": the worker leaves that sequence partial);
//   worker → parent: "frame" per written frame, "done" or "stopped" per sequence,
//                    "error <JSON>" (message, kind, file, line, field) when one fails, and
//                    "times <JSON>" (its stage times) before it exits.
// Every sequence's files are written by the worker itself, atomically, as a thread would; the
// parent holds DIR's lock and assembles the manifest.
//
//   int main() { return icub::datasets::serve_generator_worker(icub::datasets::kGeneratorWorkerFd);
//   }
#pragma once

#include <nlohmann/json.hpp>

#include "datasets/dataset_generator.hpp"

namespace icub::datasets {

inline constexpr int kGeneratorWorkerFd = 3;

// Runs the worker's side on `fd` until the parent closes it; returns the exit code (0, or 1
// after a failure, which has been reported to the parent). `factory` stands in for the twin's
// sessions (tests); by default exploration_session_factory(options.scene).
int serve_generator_worker(int fd, const SessionFactory& factory = {});

// The options a worker needs (every input that shapes the bytes) as JSON, and back. The worker's
// own copy has jobs 1, no shard, no resume and no worker command: the parent does those.
nlohmann::json worker_options_json(const GeneratorOptions& options);
GeneratorOptions worker_options_from_json(const nlohmann::json& json);

}  // namespace icub::datasets
