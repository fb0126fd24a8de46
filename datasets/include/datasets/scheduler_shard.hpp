// `--shard auto` and `--shard auto/N`: the shard of one task of a scheduler's array, read from
// the environment the scheduler gives each task (docs/datasets.md#on-a-cluster).
//
//   Slurm array job (sbatch --array=0-<N-1>[%K]): I = SLURM_ARRAY_TASK_ID. With auto/N the
//     count is given; with auto it is SLURM_ARRAY_TASK_COUNT, accepted only for an array
//     numbered 0..COUNT-1, because an index resubmitted on its own (sbatch --array=3, after its
//     task was cancelled before it started) is a one-task array whose count says 1. Job files
//     give N. A %K throttle only limits how many tasks run at once.
//   Kubernetes Indexed Job: I = JOB_COMPLETION_INDEX; the count is not in the environment, so it
//     is given: auto/N with N = the Job's completions.
// Anything else (no scheduler, a Slurm job that is not an array, an id not below N, a
// malformed variable) is a usage error on field "shard" that says what to do.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "datasets/dataset_layout.hpp"

namespace icub::datasets {

// A variable of the environment, or none when it is not set.
using Environment = std::function<std::optional<std::string>(const std::string& name)>;
Environment process_environment();

// The shard of this task (`count`: N of auto/N); `origin` says where it came from ("Slurm array
// job 81 task 3 of 0-3").
ShardSpec shard_from_scheduler(std::optional<int> count, const Environment& environment);

}  // namespace icub::datasets
