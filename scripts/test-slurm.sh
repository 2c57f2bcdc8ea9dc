#!/bin/bash
# `make test-slurm`: a single-node Slurm cluster on this machine, started from Debian's
# packages (munge, slurmctld, slurmd, slurm-client) with a private configuration under a
# temporary directory, runs sweeps through examples/slurm/submit.sh (a job array of shards and
# a dependent merge) and checks that each merged result is byte-identical to the unsharded
# `trackline sweep`. Then makes one task fail, checks that Slurm cancels the merge, reruns that
# shard alone with `submit.sh --only` as docs/sweep.md tells a user to, and checks again. Every
# daemon it started is stopped on exit.
#
#   scripts/test-slurm.sh [BUILD]     BUILD holds the trackline executable (default build)
#
# Needs root (slurmd runs jobs as their user) and nothing else running: no systemd, no
# /etc/slurm/slurm.conf, no munge service. munged, slurmctld and slurmd run in the
# foreground as children of this script, on free TCP ports, with their sockets, state, spool
# and logs in the temporary directory; the clients find the cluster through SLURM_CONF.
# KEEP=1 keeps the temporary directory (its path is printed) for a look at the logs.
set -euo pipefail

fail() { echo "test-slurm: FAIL: $*" >&2; exit 1; }
say() { echo "test-slurm: $*"; }

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-build}
[[ "$build" = /* ]] || build="$root/$build"
exe="$build/trackline"
[ -x "$exe" ] || fail "no trackline executable at $exe (build the target trackline_cli first)"
[ "$(id -u)" -eq 0 ] || fail "must run as root: slurmd starts jobs as the user who submitted them"
for tool in munged mungekey slurmctld slurmd sbatch sinfo squeue scontrol scancel python3 cmp; do
  command -v "$tool" >/dev/null || fail "$tool not found (Debian packages munge slurmctld slurmd slurm-client; make test-slurm installs them)"
done
timeout_s=${SLURM_TEST_TIMEOUT:-180}

tmp=$(mktemp -d /tmp/trackline-slurm.XXXXXX)
chmod 0755 "$tmp"
pids=()
cleanup() {
  local code=$?
  set +e
  if [ -n "${SLURM_CONF:-}" ] && [ -e "$tmp/slurmctld.started" ]; then
    # Jobs first (their slurmstepd processes are slurmd's), then the daemons.
    scancel --quiet --full --user=root 2>/dev/null
    for _ in $(seq 20); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.5; done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do kill "${pids[i]}" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 40); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    kill -0 "$pid" 2>/dev/null && { echo "test-slurm: $pid did not stop on SIGTERM: SIGKILL" >&2; kill -9 "$pid"; }
    wait "$pid" 2>/dev/null
  done
  if [ "$code" -ne 0 ]; then
    for log in "$tmp"/log/* "$tmp"/out-*/logs/*.out; do
      [ -f "$log" ] && { echo "---- $log (last 30 lines)"; tail -n 30 "$log"; }
    done >&2
  fi
  if [ "${KEEP:-0}" = 1 ]; then
    echo "test-slurm: kept $tmp" >&2
  else
    rm -rf "$tmp"
  fi
  exit "$code"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
# A closed stdout (`| head`) then fails a write instead of killing the script before cleanup.
trap '' PIPE

# ---- munge: a fresh key and a private socket ---------------------------------------------------
mkdir -p "$tmp/munge" "$tmp/log" "$tmp/state" "$tmp/spool"
chmod 0755 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key"
chmod 0400 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/log/munged.log" \
  > "$tmp/log/munged.console" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not create its socket $socket"

# ---- slurm.conf: this host as the one node, with the CPUs and memory slurmd detects ------------
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$(free_port)
# "NodeName=vm CPUs=2 Boards=1 SocketsPerBoard=1 CoresPerSocket=2 ThreadsPerCore=1 RealMemory=24104":
# the host's short name, as slurmctld and slurmd will look for it, with what slurmd detects.
node=$(slurmd -C | head -n 1)
host=$(sed -n 's/^NodeName=\([^ ]*\) .*/\1/p' <<< "$node")
[ -n "$host" ] || fail "slurmd -C printed '$node', not a node line"
export SLURM_CONF="$tmp/slurm.conf"
cat > "$SLURM_CONF" <<CONF
# Written by scripts/test-slurm.sh: one node, no cgroups, no accounting.
ClusterName=trackline-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=600
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
say "slurm.conf: $node, slurmctld on port $ctld_port, slurmd on $slurmd_port ($tmp)"

slurmctld -D -i -f "$SLURM_CONF" > "$tmp/log/slurmctld.console" 2>&1 &
pids+=($!)
touch "$tmp/slurmctld.started"
slurmd -D -f "$SLURM_CONF" -N "$host" > "$tmp/log/slurmd.console" 2>&1 &
pids+=($!)

deadline=$((SECONDS + 60))
state=""
until [ "$state" = idle ]; do
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || fail "a daemon (pid $pid) exited during start-up"; done
  [ $SECONDS -lt $deadline ] || fail "node $host not idle after 60 s (sinfo says '${state:-nothing}')"
  sleep 0.5
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
done
say "node $host is idle"

# ---- the sweeps: submit, wait, compare with the unsharded run ----------------------------------
# sweep_mc: 12 Monte Carlo cases x 3 controllers, 3 shards, every run finishes (exit 0).
# sweep_grid: 8 grid cases, 2 shards, half of the runs become non-finite (trackline exit 1,
# which the array tasks and the merge count as done: the failed rows belong in the result).
fixtures="$root/tests/cli/fixtures"
studies=(mc grid)
declare -A spec=([mc]="$fixtures/sweep_mc.yaml" [grid]="$fixtures/sweep_grid.yaml")
declare -A shards=([mc]=3 [grid]=2)
declare -A whole_code=([mc]=0 [grid]=1)

job_ids() { sed -n "s/^submit.sh: $1 job \([0-9][0-9]*\).*/\1/p" "$2"; }

# Waits until the jobs named (array or plain job ids) have left the queue.
wait_for_jobs() {
  local deadline=$((SECONDS + timeout_s))
  while [ -n "$(squeue -h -o %i --states=PENDING,CONFIGURING,RUNNING,COMPLETING,SUSPENDED --jobs="$(IFS=,; echo "$*")" 2>/dev/null)" ]; do
    [ $SECONDS -lt $deadline ] || { squeue >&2; fail "jobs $* still queued or running after $timeout_s s"; }
    sleep 0.5
  done
}

# "NAME STATE EXITCODE" per task of job ID (or for the job), e.g. "7_1 FAILED 73:0", from
# `scontrol show job` (the records stay MinJobAge = 600 s after the end).
job_states() {
  local record line name
  record=$(scontrol -o show job "$1") || fail "scontrol knows no job $1"
  while read -r line; do
    # "JobId=6 ArrayJobId=1 ArrayTaskId=1 ..." is task 1_1; a plain job is its JobId.
    name=$(sed -n 's/.*ArrayJobId=\([0-9]*\) ArrayTaskId=\([0-9]*\).*/\1_\2/p' <<< "$line")
    [ -n "$name" ] || name=$(sed 's/^JobId=\([0-9]*\).*/\1/' <<< "$line")
    echo "$name $(grep -o 'JobState=[^ ]*' <<< "$line" | cut -d= -f2) $(grep -o ' ExitCode=[^ ]*' <<< "$line" | cut -d= -f2)"
  done <<< "$record" | sort
}

# Every task of each job named ended COMPLETED with exit code 0:0.
require_completed() {
  local id name state code
  for id in "$@"; do
    while read -r name state code; do
      [ "$state $code" = "COMPLETED 0:0" ] || fail "job $name ended $state, exit code $code (its log is in the study's logs/)"
    done < <(job_states "$id")
  done
}

# The merged directory must hold the same files as the unsharded one, and every one of them
# (but itae.gp, which names its own directory) the same bytes.
compare_with_whole() {
  local merged=$1 whole=$2 f
  [ "$(cd "$merged" && ls | sort)" = "$(cd "$whole" && ls | sort)" ] ||
    fail "$merged holds $(cd "$merged" && ls | xargs), the unsharded run $(cd "$whole" && ls | xargs)"
  for f in cases.csv rows.json summary.json shard.json; do
    [ -s "$whole/$f" ] || fail "the unsharded run wrote no $f"
  done
  for f in $(cd "$whole" && ls); do
    # itae.gp names its own directory; manifest.json records the command line and the times.
    [ "$f" = itae.gp ] || [ "$f" = manifest.json ] && continue
    cmp "$merged/$f" "$whole/$f" || fail "$merged/$f differs from the unsharded sweep's"
  done
  local compared
  compared=$(cd "$whole" && ls | grep -v -e '^itae\.gp$' -e '^manifest\.json$' | xargs)
  say "$merged = unsharded, byte for byte: $compared"
}

# A third study, "fail", is mc again with its shard 1 made to fail: OUT/shards/1 is a file, so
# that task's trackline cannot create its directory (exit 73), and Slurm must cancel the merge.
mkdir -p "$tmp/out-fail/shards"
echo "not a directory" > "$tmp/out-fail/shards/1"
spec[fail]=${spec[mc]} shards[fail]=3

start=$SECONDS
ids=()
for s in "${studies[@]}" fail; do
  TRACKLINE="$exe" "$root/examples/slurm/submit.sh" --no-figures "${spec[$s]}" "${shards[$s]}" "$tmp/out-$s" \
    | tee "$tmp/submit-$s.txt"
  ids+=($(job_ids "sweep array" "$tmp/submit-$s.txt") $(job_ids merge "$tmp/submit-$s.txt"))
done
[ ${#ids[@]} -eq 6 ] || fail "submit.sh did not print two job ids per study: ${ids[*]}"
wait_for_jobs "${ids[@]}"
say "3 arrays and their merges left the queue in $((SECONDS - start)) s"
require_completed "${ids[@]:0:4}"

for s in "${studies[@]}"; do
  for ((k = 0; k < ${shards[$s]}; ++k)); do
    grep -q "\"shard\": $k," "$tmp/out-$s/shards/$k/shard.json" || fail "out-$s/shards/$k/shard.json is not shard $k"
  done
  code=0
  "$exe" sweep "${spec[$s]}" --jobs 2 --no-figures --out "$tmp/whole-$s" > "$tmp/whole-$s.txt" 2>&1 || code=$?
  [ "$code" -eq "${whole_code[$s]}" ] || { cat "$tmp/whole-$s.txt" >&2; fail "unsharded sweep of $s exited $code, expected ${whole_code[$s]}"; }
  compare_with_whole "$tmp/out-$s/merged" "$tmp/whole-$s"
done
grep -q "some of its runs failed" "$tmp"/out-grid/logs/sweep-*.out ||
  fail "no grid shard log says that some of its runs failed"

# ---- a failed task, rerun alone (docs/sweep.md, "When a shard fails") --------------------------
array=${ids[4]} merge=${ids[5]}
expected="${array}_0 COMPLETED 0:0
${array}_1 FAILED 73:0
${array}_2 COMPLETED 0:0"
[ "$(job_states "$array")" = "$expected" ] ||
  fail "the failing array ended $(job_states "$array" | xargs), expected task 1 FAILED 73:0 and the others COMPLETED"
[ "$(job_states "$merge" | cut -d' ' -f2)" = CANCELLED ] ||
  fail "the merge after a failed task ended $(job_states "$merge"), expected CANCELLED"
[ ! -e "$tmp/out-fail/merged" ] || fail "a merge was written although shard 1 failed"
say "a failed task (exit 73): the merge was cancelled"
rm "$tmp/out-fail/shards/1"
TRACKLINE="$exe" "$root/examples/slurm/submit.sh" --no-figures --only 1 "${spec[fail]}" "${shards[fail]}" "$tmp/out-fail" \
  | tee "$tmp/submit-rerun.txt"
rerun=($(job_ids "sweep array" "$tmp/submit-rerun.txt") $(job_ids merge "$tmp/submit-rerun.txt"))
[ ${#rerun[@]} -eq 2 ] || fail "submit.sh --only did not print two job ids"
wait_for_jobs "${rerun[@]}"
require_completed "${rerun[@]}"
[ "$(job_states "${rerun[0]}" | cut -d' ' -f1)" = "${rerun[0]}_1" ] || fail "the rerun was not task 1 alone: $(job_states "${rerun[0]}" | xargs)"
compare_with_whole "$tmp/out-fail/merged" "$tmp/whole-mc"

say "PASS in $SECONDS s: Slurm arrays of 3 and 2 shards and their merges, and a failed shard rerun alone, all equal the unsharded sweeps"
