#!/usr/bin/env bash
# The cluster test (CTest label `cluster`): on a real single-node Slurm (tools/cluster/slurm-local.sh),
# a 4-task array job of tools/cluster/generate.sbatch writes a small hello-icubworld plan, each
# shard to node-local scratch; task 2 is cancelled midway (scancel of its array index) and
# requeued; tools/cluster/merge.sbatch merges the shards and verifies the result. The merged
# dataset must be byte for byte the dataset of one process (summary.json aside: it holds the run's
# speed), `dataset verify` must pass on it, and fail on each broken copy of it.
#
# Usage: slurm_array_test.sh ICUB_TWIN SOURCE_DIR
set -euo pipefail
cli=$1
source_dir=$2
frames=${ICUB_TWIN_CLUSTER_FRAMES:-10}
work=$(mktemp -d /tmp/icub-twin-cluster-XXXXXX)
chmod 755 "$work"  # munged refuses a socket below a folder that others cannot enter
export ICUB_TWIN_SLURM_DIR=$work/slurm

fail() { echo "cluster test: FAILED: $*" >&2; exit 1; }
step() { echo "cluster test: $*" >&2; }
cleanup() {
  "$source_dir/tools/cluster/slurm-local.sh" stop >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

# The state of one array task (PENDING, RUNNING, COMPLETED, CANCELLED, ...).
task_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }

wait_for() {  # wait_for SECONDS DESCRIPTION COMMAND...
  local seconds=$1 what=$2
  shift 2
  for ((i = 0; i < seconds * 2; i++)); do
    if "$@"; then return 0; fi
    sleep 0.5
  done
  fail "timed out after ${seconds} s waiting for $what"
}

slurm_environment=$("$source_dir/tools/cluster/slurm-local.sh" start) || fail "the local Slurm did not start"
eval "$slurm_environment"
out=$work/shared/hello
mkdir -p "$work/shared" "$work/scratch" "$work/logs"

step "submitting a 4-task array job ($frames frames per sequence)"
job=$(ICUB_TWIN=$cli ICUB_TWIN_SCRATCH=$work/scratch \
  sbatch --parsable --array=0-3 -c 1 -o "$work/logs/%A_%a.log" \
  "$source_dir/tools/cluster/generate.sbatch" 4 hello-icubworld "$out" --frames "$frames")
job=${job%%;*}

# Task 2 is cancelled once it has completed a sequence and is working on the next one.
has_progress() { compgen -G "$work/scratch/$job-2/sequences/*/*/*.jsonl" >/dev/null; }
wait_for 300 "task 2 to complete a sequence" has_progress
scancel "${job}_2"
wait_for 60 "task 2 to be cancelled" bash -c "[[ \$(scontrol show job ${job}_2 | grep -o 'JobState=[A-Z]*') == JobState=CANCELLED ]]"
[[ ! -d $out.shards/shard-2 ]] || fail "a cancelled task copied its shard back"
step "task 2 cancelled midway; requeueing it"
scontrol requeue "${job}_2"

all_done() { [[ -z $(squeue -h -j "$job" 2>/dev/null) ]]; }
wait_for 900 "the array job to finish" all_done
for task in 0 1 2 3; do
  state=$(task_state "${job}_$task")
  [[ $state == COMPLETED ]] || fail "task $task ended $state (log: $(tail -3 "$work/logs/${job}_$task.log" 2>/dev/null))"
done
grep -q "already complete" "$work/logs/${job}_2.log" ||
  fail "the requeued task did not resume (no sequence was already complete): $(cat "$work/logs/${job}_2.log")"

step "merging with tools/cluster/merge.sbatch"
merge=$(ICUB_TWIN=$cli sbatch --parsable --wait -o "$work/logs/merge.log" \
  "$source_dir/tools/cluster/merge.sbatch" "$out") ||
  fail "the merge job failed: $(cat "$work/logs/merge.log")"
grep -q "manifest and summary consistent" "$work/logs/merge.log" || fail "merge log: $(cat "$work/logs/merge.log")"

step "generating the same plan in one process"
"$cli" -q generate --preset hello-icubworld --frames "$frames" --out "$work/one" --jobs 2 >/dev/null
# Regular files only: a run that found no crop leaves an empty crops/<mode>/<split>/ folder, which
# holds nothing and is not merged.
file_sums() { (cd "$1" && find . -type f ! -name summary.json -print0 | sort -z | xargs -0 sha256sum); }
file_sums "$out" >"$work/merged.sums"
file_sums "$work/one" >"$work/one.sums"
grep -q " ./crops/human/" "$work/one.sums" || fail "no human-mode crop to compare: use more frames"
diff "$work/merged.sums" "$work/one.sums" >"$work/diff.txt" ||
  fail "the merged dataset differs from one process: $(head -5 "$work/diff.txt")"

step "verify fails on each broken copy"
broken() {  # broken NAME EXPECTED-WORD COMMAND...: break a copy, verify must exit 1 naming it
  local name=$1 word=$2
  shift 2
  rm -rf "$work/broken"
  cp -a "$out" "$work/broken"
  (cd "$work/broken" && "$@")
  local status=0
  "$cli" dataset verify "$work/broken" >"$work/verify.txt" 2>&1 || status=$?
  [[ $status -eq 1 ]] || fail "verify of a copy with $name exited $status"
  grep -q "$word" "$work/verify.txt" || fail "verify of a copy with $name: $(cat "$work/verify.txt")"
}
first_frame=$(cd "$out" && ls frames/human/train/*/00000.png | head -1)
broken "a deleted frame" "damaged: " rm "$first_frame"
broken "a flipped byte" "damaged: " python3 -c "
import sys; p='$first_frame'; b=bytearray(open(p,'rb').read()); b[len(b)//2]^=1; open(p,'wb').write(b)"
broken "an extra file" "extra: frames/stray.png" touch frames/stray.png
broken "a stale manifest" "inconsistent: manifest.jsonl" sed -i '$d' manifest.jsonl
broken "a missing sequence" "pending: " bash -c "rm \$(ls sequences/robot/test/*.jsonl | head -1)"
step "passed (array job $job, merge job $merge)"
