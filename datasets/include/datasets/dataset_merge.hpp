// `icub-twin dataset merge OUT SHARD_DIR...`: one dataset from shards that each wrote their own
// directory (`generate --shard I/N --out SHARD_DIR`, e.g. on node-local disks).
//
// Every shard directory must record the same inputs (generator.json: preset, seed, frames,
// resolution, scene, image settings, format, version); the first difference is an error naming
// both directories. Every complete sequence of every shard is checked first — its record parses
// and every file it lists has its recorded size (and checksum, with `verify`) — and a sequence
// found in two shards is an error (two shards with one index): nothing is placed while anything
// is wrong. Then each sequence's files are hard-linked into OUT (copied where a link cannot be
// made, across file systems; a copy's checksum is always compared), and its record is written
// last, atomically: a merge cut short (killed, disk full) leaves OUT resumable, and the next
// merge skips the sequences already placed. When every planned sequence is in OUT, the manifest
// and summary.json are assembled over the whole plan; otherwise the missing ones are listed
// (pending in a shard, or in none) and the merge is an error to be run again. With no shard
// directories, OUT is a directory the shards shared: it is checked and assembled the same way.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "datasets/dataset_generator.hpp"

namespace icub::datasets {

struct MergeOptions {
  std::filesystem::path out;
  std::vector<std::filesystem::path> shards;
  bool verify = false;  // read every file to compare its checksum (copies always are)
  bool copy = false;    // copy even where a hard link could be made
  std::function<void(const std::string& line)> notice;  // one line per shard and at the end
};

struct MergeResult {
  std::size_t sequences_placed = 0;   // by this merge
  std::size_t sequences_already = 0;  // in OUT from an earlier merge
  std::size_t files_linked = 0, files_copied = 0;
  std::vector<std::string> missing;        // planned sequences complete in no shard
  std::optional<GeneratorResult> dataset;  // the manifest and summary, once nothing is missing
};

MergeResult merge_datasets(const MergeOptions& options);

}  // namespace icub::datasets
