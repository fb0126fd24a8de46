#!/usr/bin/env bash
# The last step of an array job of tools/cluster/generate.sbatch: one dataset, checked.
#
#   sbatch --dependency=afterok:<array job id> tools/cluster/merge.sbatch OUT
#
# With OUT.shards/ (the shards were written to node-local scratch), merges them into OUT;
# otherwise the shards shared OUT, which is checked and assembled. Then `dataset verify OUT`.
#SBATCH --job-name=icub-twin-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=icub-twin-merge-%j.log
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: sbatch --dependency=afterok:<job> $0 OUT" >&2
  exit 2
fi
out=$1
icub_twin=${ICUB_TWIN:-icub-twin}
shards=()
if [[ -d $out.shards ]]; then
  for shard in "$out.shards"/shard-*; do
    [[ $shard == *.partial ]] || shards+=("$shard")
  done
fi
"$icub_twin" dataset merge "$out" "${shards[@]}"
"$icub_twin" dataset verify "$out"
