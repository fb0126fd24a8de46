#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for tests and CI: munged + slurmctld + slurmd, all
# started directly as daemons (CI containers run no init system), everything they write kept in one
# state directory.
#
#   tools/cluster/slurm-local.sh start    # prints `export SLURM_CONF=...` on stdout, messages on stderr
#   tools/cluster/slurm-local.sh status   # exit 0 when the cluster is up and the node can take jobs
#   tools/cluster/slurm-local.sh stop     # cancels the jobs, stops the three daemons, waits for them
#
#   eval "$(tools/cluster/slurm-local.sh start)" && sbatch --array=0-3 -c 1 --wrap '...'
#
# Environment:
#   ICUB_TWIN_SLURM_DIR    state directory (default /tmp/icub-twin-slurm): slurm.conf, munge key and
#                          socket, controller state, slurmd spool, pid files, logs under log/
#   ICUB_TWIN_SLURM_PORT   slurmctld's port (default 6817); slurmd listens on the next one
#   ICUB_TWIN_SLURM_WAIT   seconds `start` waits for the node to become idle (default 60)
#
# Built for Debian 12's Slurm 22.05 (packages slurmctld, slurmd, slurm-client, munge: tools/setup.sh).
# It runs as root, as CI does: SlurmUser=root and SlurmdUser=root, which is fine for a throw-away test
# cluster on one machine and spares creating a slurm user and chown-ing the state directory.
# Each `start` begins with an empty job state (job ids from 1 again); the logs of the previous run are
# kept as *.log.1. `start` takes about 0.5-1 s, `stop` about 4 s (the daemons' own shutdown).
#
# What this Slurm (22.05.8) does with one array task, checked on this cluster (job 6, --array=0-3):
#   - scancel 6_2 while it runs: SIGTERM, SIGKILL KillWait=2 s later; the task ends CANCELLED
#     (ExitCode 143:0) and stays known to scontrol for MinJobAge.
#   - scontrol requeue 6_2 then works (exit 0): the task goes back to PENDING, Restarts=1, and runs
#     again with the same SLURM_ARRAY_TASK_ID/_COUNT/_MIN/_MAX, SLURM_RESTART_COUNT=1, its output file
#     truncated. It waits cred_expire (+1 s) before it may start: 120 s by default, 10 s here.
#   - scontrol requeue also works on a running task (no scancel needed) and on a FAILED or COMPLETED
#     one; on a task that is still pending it fails: "Job is pending execution".
#   - scancel of a task that never started removes it: scontrol show job / requeue then answer
#     "Invalid job id specified". The only way to run that index again is a new job,
#     sbatch --array=2 ..., whose SLURM_ARRAY_TASK_COUNT is 1 and _MIN = _MAX = 2: a task must not
#     derive the shard count from those (pass N explicitly, e.g. --shard "$SLURM_ARRAY_TASK_ID/N").
set -euo pipefail

state_dir=${ICUB_TWIN_SLURM_DIR:-/tmp/icub-twin-slurm}
ctld_port=${ICUB_TWIN_SLURM_PORT:-6817}
slurmd_port=$((ctld_port + 1))
start_wait=${ICUB_TWIN_SLURM_WAIT:-60}
conf=$state_dir/slurm.conf
munge_dir=$state_dir/munge
munge_socket=$munge_dir/munge.socket
run_dir=$state_dir/run
log_dir=$state_dir/log
node=$(hostname -s)
# Client commands (sinfo, squeue, scancel) run from this script find the cluster through this.
export SLURM_CONF=$conf

say() { echo "slurm-local: $*" >&2; }
die() { say "error: $*"; exit 1; }

# The pid in a daemon's pid file, when that process is alive and is that daemon (pids get reused, so
# a stale file must not make us signal, or count as running, some unrelated process).
live_pid() {
  local name=$1 pid_file=$2 pid comm
  [[ -r "$pid_file" ]] || return 1
  pid=$(tr -cd '0-9' <"$pid_file")
  [[ -n "$pid" ]] && [[ -r /proc/$pid/comm ]] || return 1
  comm=$(cat "/proc/$pid/comm" 2>/dev/null) || return 1
  [[ "$comm" == "$name"* ]] || return 1
  echo "$pid"
}
munged_pid() { live_pid munged "$munge_dir/munged.pid"; }
slurmctld_pid() { live_pid slurmctld "$run_dir/slurmctld.pid"; }
slurmd_pid() { live_pid slurmd "$run_dir/slurmd.pid"; }

# The node's state as sinfo prints it (idle, mixed, allocated, down*, ...), empty when unreachable.
node_state() { sinfo -h -n "$node" -o %T 2>/dev/null | head -1 || true; }

is_up() {
  munged_pid >/dev/null && slurmctld_pid >/dev/null && slurmd_pid >/dev/null || return 1
  local state
  state=$(node_state)
  # "mixed" and "allocated" are up too: the node is running jobs. "*" marks a node not responding;
  # drained, down and invalid states cannot take jobs.
  [[ "$state" =~ ^(idle|mixed|allocated|completing)$ ]]
}

log_tails() {
  local log
  for log in "$munge_dir/munged.log" "$log_dir/slurmctld.log" "$log_dir/slurmd.log"; do
    [[ -s "$log" ]] || continue
    echo "----- last lines of $log" >&2
    tail -n 15 "$log" >&2
  done
}

require_commands() {
  local command missing=()
  for command in munged mungekey munge unmunge slurmctld slurmd sinfo squeue scancel scontrol; do
    command -v "$command" >/dev/null || missing+=("$command")
  done
  [[ ${#missing[@]} -eq 0 ]] || die "missing ${missing[*]} (tools/setup.sh installs slurmctld, slurmd, slurm-client and munge)"
  [[ $(id -u) -eq 0 ]] || die "needs root: the test cluster runs its daemons as root (SlurmUser=root)"
}

start_munge() {
  munged_pid >/dev/null && return 0
  # A key of our own, so the cluster needs nothing from /etc/munge and cannot talk to another one.
  if [[ ! -s "$munge_dir/munge.key" ]]; then
    mungekey --create --keyfile="$munge_dir/munge.key" >/dev/null
  fi
  chmod 600 "$munge_dir/munge.key"
  rm -f "$munge_socket" "$munge_socket.lock" "$munge_dir/munged.pid"
  munged --socket="$munge_socket" --key-file="$munge_dir/munge.key" --pid-file="$munge_dir/munged.pid" \
    --log-file="$munge_dir/munged.log" --seed-file="$munge_dir/munged.seed" ||
    { log_tails; die "munged did not start"; }
  local _
  for _ in $(seq 50); do
    if munge -n -S "$munge_socket" 2>/dev/null | unmunge -S "$munge_socket" >/dev/null 2>&1; then
      return 0
    fi
    sleep 0.1
  done
  log_tails
  die "munged does not answer on $munge_socket"
}

write_conf() {
  local cpus memory_mb
  cpus=$(nproc)
  # slurmd reports MemTotal in MiB too; a configured RealMemory above what it reports would make
  # slurmctld mark the node invalid.
  memory_mb=$(awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo)
  cat >"$conf.tmp" <<EOF
# Generated by tools/cluster/slurm-local.sh: a single-node test cluster (regenerated by each start).
ClusterName=icubtwin
# The address is given so that nothing depends on the host name resolving.
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
# root for both: a throw-away test cluster started by root (CI), no slurm user or chown needed.
SlurmUser=root
SlurmdUser=root
# Our own munged, through its socket in the state directory (used by auth and by job credentials).
# cred_expire is also how long a requeued job waits before it may start again: 10 s instead of the
# default 120 s (launch credentials on one machine are used within a second).
AuthType=auth/munge
AuthInfo=socket=$munge_socket,cred_expire=10
CredType=cred/munge
StateSaveLocation=$state_dir/ctld
SlurmdSpoolDir=$state_dir/spool
SlurmctldPidFile=$run_dir/slurmctld.pid
SlurmdPidFile=$run_dir/slurmd.pid
SlurmctldLogFile=$log_dir/slurmctld.log
SlurmdLogFile=$log_dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups in a container: processes are tracked through their parents, no binding, no limits.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
# No slurmdbd: no accounting, so no sacct; job states come from squeue and scontrol show job.
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
# Cores are the consumable resource, so several 1-CPU tasks (-c 1) share the node at once.
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Jobs start within a second or two of being submitted or of a CPU freeing up: backfill every
# second, and the main scheduler at most every 2 s on its own (it also runs on each submit/end).
SchedulerParameters=bf_interval=1,sched_interval=2,sched_min_interval=100000
# Only used by gang scheduling, which is off; kept short should it be turned on.
SchedulerTimeSlice=5
# A node that was down comes back by itself once its slurmd registers with a valid configuration.
ReturnToService=2
SlurmdTimeout=30
SlurmctldTimeout=30
MessageTimeout=10
InactiveLimit=0
# No mail is sent (the default mail program is not installed; slurmctld logs an error without this).
MailProg=/bin/true
# scancel: SIGTERM, then SIGKILL after 2 s rather than 30.
KillWait=2
# Finished jobs stay visible to scontrol show job / squeue -t all for 5 minutes.
MinJobAge=300
# Up to 10000 shards in one array job (indices 0-10000).
MaxArraySize=10001
MaxJobCount=20000
# Batch jobs may be requeued (scontrol requeue, or after a node failure).
JobRequeue=1
# The node's own idea of its hardware (a container may see more CPUs than nproc) does not override
# this configuration.
SlurmdParameters=config_overrides
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  mv "$conf.tmp" "$conf"
}

# Waits up to $2 seconds for the process $1 (a pid) to exit.
wait_exit() {
  local pid=$1 seconds=$2 _
  for _ in $(seq $((seconds * 10))); do
    [[ -d /proc/$pid ]] || return 0
    sleep 0.1
  done
  return 1
}

# Stops the named daemons together (each takes 1.5-2 s to exit after SIGTERM): SIGTERM, then
# SIGKILL for any still running 15 s later.
stop_daemons() {
  local name pid pids=() names=() i
  for name in "$@"; do
    pid=$("${name}_pid") || continue
    kill -TERM "$pid" 2>/dev/null || true
    pids+=("$pid")
    names+=("$name")
  done
  for i in "${!pids[@]}"; do
    wait_exit "${pids[i]}" 15 && continue
    say "${names[i]} (${pids[i]}) still running 15 s after SIGTERM: SIGKILL"
    kill -KILL "${pids[i]}" 2>/dev/null || true
    wait_exit "${pids[i]}" 5 || die "${names[i]} (${pids[i]}) does not exit"
  done
}

cmd_stop() {
  local any=0 _
  munged_pid >/dev/null && any=1
  slurmctld_pid >/dev/null && any=1
  slurmd_pid >/dev/null && any=1
  if [[ $any -eq 0 ]]; then
    say "not running ($state_dir)"
    return 0
  fi
  # Cancel the jobs first: a job's slurmstepd outlives slurmd, and would be left behind.
  if slurmctld_pid >/dev/null && slurmd_pid >/dev/null && [[ -n "$(squeue -h -o %i 2>/dev/null)" ]]; then
    scancel --quiet --full --user=root 2>/dev/null || scancel --quiet --user=root 2>/dev/null || true
    for _ in $(seq 100); do
      [[ -z "$(squeue -h -o %i 2>/dev/null)" ]] && break
      sleep 0.1
    done
    [[ -z "$(squeue -h -o %i 2>/dev/null)" ]] || say "jobs still listed after scancel: $(squeue -h -o '%i %T' | tr '\n' ' ')"
  fi
  stop_daemons slurmd slurmctld
  # munged last: the Slurm daemons authenticate through it until they are gone.
  stop_daemons munged
  say "stopped ($state_dir)"
}

cmd_status() {
  if is_up; then
    say "up: node $node $(node_state), conf $conf"
    return 0
  fi
  local part pid
  for part in munged slurmctld slurmd; do
    if pid=$("${part}_pid"); then say "$part running ($pid)"; else say "$part not running"; fi
  done
  slurmctld_pid >/dev/null && say "node $node: $(node_state || true)"
  return 1
}

stop_on_failure() {
  local status=$?
  [[ $status -eq 0 ]] || cmd_stop >/dev/null 2>&1 || true
}

cmd_start() {
  require_commands
  if is_up; then
    say "already running: node $node $(node_state), conf $conf"
    echo "export SLURM_CONF=$conf"
    return 0
  fi
  # Half a cluster (a daemon died, or an earlier start failed half-way): start over.
  if munged_pid >/dev/null || slurmctld_pid >/dev/null || slurmd_pid >/dev/null; then
    say "partly running: stopping it first"
    cmd_stop
  fi
  local started=$SECONDS started_at=${EPOCHREALTIME:-0} log
  mkdir -p "$state_dir" "$munge_dir" "$run_dir" "$log_dir"
  # munged refuses a socket whose directories others cannot enter, or can write to; the key itself
  # is kept 0600.
  chmod 755 "$state_dir" "$munge_dir"
  # An empty job state for each start: tests see job ids from 1 and no jobs of an earlier run.
  rm -rf "$state_dir/ctld" "$state_dir/spool"
  mkdir -p "$state_dir/ctld" "$state_dir/spool"
  for log in "$log_dir/slurmctld.log" "$log_dir/slurmd.log" "$munge_dir/munged.log"; do
    if [[ -e "$log" ]]; then mv -f "$log" "$log.1"; fi
  done
  # A failed start leaves no daemon behind (the logs stay).
  trap stop_on_failure EXIT

  # Another cluster (or anything else) on our ports would make the daemons exit with "Address
  # already in use" in their logs only; say it plainly instead.
  local port
  for port in "$ctld_port" "$slurmd_port"; do
    if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      die "port $port is in use (another Slurm?): set ICUB_TWIN_SLURM_PORT to another slurmctld port"
    fi
  done

  start_munge
  write_conf
  slurmctld -f "$conf" || { log_tails; die "slurmctld did not start"; }
  slurmd -f "$conf" -N "$node" || { log_tails; die "slurmd did not start"; }

  local state=""
  while ((SECONDS - started < start_wait)); do
    slurmctld_pid >/dev/null || { sleep 0.5; slurmctld_pid >/dev/null || { log_tails; die "slurmctld exited"; }; }
    slurmd_pid >/dev/null || { sleep 0.5; slurmd_pid >/dev/null || { log_tails; die "slurmd exited"; }; }
    state=$(node_state)
    [[ "$state" == idle ]] && break
    sleep 0.2
  done
  if [[ "$state" != idle ]]; then
    log_tails
    die "node $node not idle after ${start_wait} s (state: ${state:-no answer from slurmctld})"
  fi
  trap - EXIT
  say "up in $(awk -v a="$started_at" -v b="${EPOCHREALTIME:-0}" 'BEGIN { printf "%.1f", b - a }') s: node $node ($(nproc) CPUs), partition debug, state in $state_dir"
  echo "export SLURM_CONF=$conf"
}

case "${1:-}" in
  start) cmd_start ;;
  stop) cmd_stop ;;
  status) cmd_status ;;
  *)
    echo "usage: $0 start|stop|status   (state in \${ICUB_TWIN_SLURM_DIR:-/tmp/icub-twin-slurm})" >&2
    exit 2
    ;;
esac
