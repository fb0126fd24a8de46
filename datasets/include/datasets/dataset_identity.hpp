// DIR/generator.json: every input that shapes a dataset's bytes (docs/reliability.md), written
// by the first run into DIR and compared by every later one, by `dataset merge` across shard
// directories and by `dataset verify` to know the plan:
//   {"format": 3, "generator_version": "0.1.0", "preset", "seed", "frames", "resolution": [w, h],
//    "scene": {"path", "fnv1a64"} or "none", "objects": the same for a user-object folder (its
//    files' names and bytes), "png_compression", "jpeg_quality", "categories",
//    "instances", "cue", "sequences"}
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "datasets/dataset_generator.hpp"

namespace icub::datasets {

// The identity of a run's dataset (reads the scene file to hash it).
nlohmann::json dataset_identity(const GeneratorOptions& options, const DatasetPlan& plan);

// DIR/generator.json, or none when DIR has none; icub::Error naming the file when it is not a
// JSON object.
std::optional<nlohmann::json> read_dataset_identity(const std::filesystem::path& directory);

// The first input in which `existing` and `wanted` differ, as "seed=1, not 2", in a fixed
// order; none when they agree. Keys `existing` lacks (an older generator.json) are not compared;
// a scene is compared by its content, not its path.
std::optional<std::string> identity_difference(const nlohmann::json& existing,
                                               const nlohmann::json& wanted);

// Whether records of this identity predate file lists (no "format").
bool identity_predates_file_lists(const nlohmann::json& identity);

// Generator options that give the identity's plan: preset, seed, frames, resolution and image
// settings (the scene is recorded by hash, and the plan does not depend on it). icub::Error
// naming `source` for a missing or malformed key.
GeneratorOptions options_from_identity(const nlohmann::json& identity, const std::string& source);

}  // namespace icub::datasets
