#!/bin/bash
# Submits a trackline sweep to Slurm as a job array of N shards (sweep.sbatch) and the merge
# that joins them (merge.sbatch), which starts once every task has succeeded
# (docs/sweep.md, "On a cluster").
#
#   examples/slurm/submit.sh [OPTIONS] SPEC N OUT [-- SBATCH_OPTION...]
#
#   SPEC  the sweep spec
#   N     the number of shards: array tasks 0 ... N-1, task K running --shard K/N
#   OUT   the study's directory on a filesystem every node sees:
#           OUT/shards/K   shard K's outputs (cases.csv, rows.json, summary.json, shard.json)
#           OUT/merged     the merged result, byte-identical to the unsharded sweep
#           OUT/logs       each job's stdout and stderr: sweep-JOBID_K.out, merge-JOBID.out
#
# Options:
#   --cpus-per-task C  cores per shard (sweep --jobs C); default 1
#   --only LIST        submit only these array tasks, e.g. 3 or 3,7 or 4-6 (a rerun of failed
#                      shards; the other shard directories must already be complete), and a
#                      new merge after them
#   --no-figures       shards and merge write the figure's gnuplot script but do not run gnuplot
# Options after `--` go to both sbatch commands (e.g. -- --partition=long --time=2:00:00), as
# do the SBATCH_* environment variables.
#
# Environment: TRACKLINE, the trackline executable the jobs run (default: `trackline` on the
# jobs' PATH); it is passed to the jobs, which inherit the submitting environment.
#
# The merge is submitted with --dependency=afterok and --kill-on-invalid-dep=yes: if a task
# fails (trackline could not write its shard, the node died, the time limit struck), Slurm
# cancels the merge; rerun the failed tasks with --only, which submits a fresh merge.
set -euo pipefail

die() { echo "submit.sh: $*" >&2; exit 64; }
usage="usage: submit.sh [--cpus-per-task C] [--only LIST] [--no-figures] SPEC N OUT [-- SBATCH_OPTION...]"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cpus=1 only="" figures=()
positional=()
while [ $# -gt 0 ]; do
  case $1 in
    --cpus-per-task) [ $# -ge 2 ] || die "$usage"; cpus=$2; shift 2 ;;
    --only) [ $# -ge 2 ] || die "$usage"; only=$2; shift 2 ;;
    --no-figures) figures=(--no-figures); shift ;;
    --) shift; break ;;
    -*) die "unknown option '$1'; $usage" ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -eq 3 ] || die "$usage"
extra=("$@")
spec=${positional[0]} shards=${positional[1]} out=${positional[2]}
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "N = '$shards' is not a whole number >= 1"
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || die "--cpus-per-task '$cpus' is not a whole number >= 1"
[ -r "$spec" ] || die "cannot read the spec '$spec'"
command -v sbatch >/dev/null || die "sbatch not found: is this a Slurm login node?"
array="0-$((shards - 1))"
if [ -n "$only" ]; then
  [[ "$only" =~ ^[0-9]+(-[0-9]+)?(,[0-9]+(-[0-9]+)?)*$ ]] || die "--only '$only' is not a list like 3 or 3,7 or 4-6"
  for item in ${only//,/ }; do
    for k in ${item//-/ }; do
      [ "$k" -lt "$shards" ] || die "--only: $k is not a shard of $shards (K runs from 0 to N-1)"
    done
  done
  array=$only
fi

# The jobs start in the submit directory, but absolute paths survive a cd in between.
spec=$(realpath "$spec")
out=$(realpath -m "$out")
mkdir -p "$out/shards" "$out/logs"
export TRACKLINE="${TRACKLINE:-trackline}"

# sbatch --parsable prints "JOBID" or "JOBID;CLUSTER".
sweep_id=$(sbatch --parsable --array="$array" --cpus-per-task="$cpus" --output="$out/logs/sweep-%A_%a.out" \
  "${extra[@]}" "$here/sweep.sbatch" "$spec" "$out" "$shards" "${figures[@]}")
sweep_id=${sweep_id%%;*}
echo "submit.sh: sweep array job $sweep_id: tasks $array, shard K/$shards of $spec into $out/shards/K"
merge_id=$(sbatch --parsable --dependency="afterok:$sweep_id" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge-%j.out" "${extra[@]}" "$here/merge.sbatch" "$out" "$shards" "${figures[@]}")
merge_id=${merge_id%%;*}
echo "submit.sh: merge job $merge_id after every task of $sweep_id has succeeded: $out/merged"
