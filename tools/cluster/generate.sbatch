#!/usr/bin/env bash
# One shard of a dataset per task of a Slurm array job (docs/datasets.md#on-a-cluster).
#
#   job=$(sbatch --parsable --array=0-7 tools/cluster/generate.sbatch 8 hello-icubworld /shared/hello)
#   sbatch --dependency=afterok:$job tools/cluster/merge.sbatch /shared/hello
#
# Arguments: SHARDS PRESET OUT [more `icub-twin generate` flags, e.g. --frames 50 --seed 3].
# The task's shard is `--shard auto/SHARDS`: I is the task id. N is given rather than read from
# the array, because an index resubmitted on its own (`sbatch --array=3 ...` after its task was
# cancelled before it started) is a one-task array. `--resume` makes a requeued or resubmitted
# task carry on where it stopped. Where the task writes:
#   ICUB_TWIN_SCRATCH unset  shards share OUT (a shared file system); merge.sbatch assembles it;
#   ICUB_TWIN_SCRATCH=DIR    the shard is written to node-local DIR/<job>-<task> and copied to
#                            OUT.shards/shard-<task> when complete; merge.sbatch merges those.
# ICUB_TWIN is the icub-twin binary (default: the one on PATH).
#SBATCH --job-name=icub-twin-generate
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=icub-twin-generate-%A_%a.log
set -euo pipefail

if [[ $# -lt 3 ]]; then
  echo "usage: sbatch --array=0-<N-1> $0 N PRESET OUT [generate flags...]" >&2
  exit 2
fi
shards=$1
preset=$2
out=$3
shift 3
icub_twin=${ICUB_TWIN:-icub-twin}
jobs=${SLURM_CPUS_PER_TASK:-1}
task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task: submit with sbatch --array=0-<N-1>}

if [[ -z ${ICUB_TWIN_SCRATCH:-} ]]; then
  exec "$icub_twin" generate --preset "$preset" --out "$out" --shard "auto/$shards" --resume \
    --jobs "$jobs" "$@"
fi

scratch=$ICUB_TWIN_SCRATCH/${SLURM_ARRAY_JOB_ID:-job}-$task
final=$out.shards/shard-$task
# A requeued task on another node starts from what an earlier run copied back.
if [[ -d $final && ! -d $scratch ]]; then
  mkdir -p "$(dirname "$scratch")"
  cp -a "$final" "$scratch"
fi
"$icub_twin" generate --preset "$preset" --out "$scratch" --shard "auto/$shards" --resume \
  --jobs "$jobs" "$@"
"$icub_twin" dataset verify "$scratch" --shard "auto/$shards" --sizes-only
# Copied under a temporary name and renamed, so OUT.shards never holds half a shard.
mkdir -p "$out.shards"
rm -rf "$final.partial"
cp -a "$scratch" "$final.partial"
rm -rf "$final"
mv "$final.partial" "$final"
rm -rf "$scratch"
