#!/bin/bash
# One shard of a trackline sweep as one task of a Slurm job array (docs/sweep.md, "On a
# cluster"). examples/slurm/submit.sh submits it together with the merge; by hand:
#
#   sbatch --array=0-15 --cpus-per-task=8 examples/slurm/sweep.sbatch SPEC OUT [N] [--no-figures]
#
# Task K of the array runs `trackline sweep SPEC --shard K/N --jobs $SLURM_CPUS_PER_TASK`
# into OUT/shards/K; `trackline merge` (examples/slurm/merge.sbatch) joins OUT/shards/0 ...
# OUT/shards/N-1 once every task has ended.
#
#   SPEC  the sweep spec (give an absolute path, or one relative to the submit directory,
#         which is where Slurm starts the job)
#   OUT   the study's directory; OUT/shards/K is this task's, written whole or not at all
#   N     the number of shards. Default: $SLURM_ARRAY_TASK_COUNT, which is N only for the
#         whole array --array=0-(N-1); to rerun some shards (--array=3,7) give N.
#
# Environment: TRACKLINE, the trackline executable (default: `trackline` on PATH).
# Slurm's options (--partition, --time, --cpus-per-task, --output, ...) come from the sbatch
# command line or the SBATCH_* environment variables; the defaults below are one core and
# Slurm's own time limit.
#
# Exit status: 0 when the shard's outputs are written, including when some of its runs failed
# numerically or were refused by the scenario rules (trackline's exit code 1: those rows carry
# their reasons in cases.csv and belong in the merge); trackline's exit code otherwise (64
# usage, 65 invalid spec, 66 unreadable input, 73/74 output not written), so that a merge
# submitted with --dependency=afterok does not start.
#
#SBATCH --job-name=trackline-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail

die() { echo "sweep.sbatch: $*" >&2; exit 64; }
[ $# -ge 2 ] || die "usage: sbatch --array=0-(N-1) sweep.sbatch SPEC OUT [N] [--no-figures]"
spec=$1 out=$2
shift 2
shards=${SLURM_ARRAY_TASK_COUNT:-}
if [ $# -ge 1 ] && [ "$1" != --no-figures ]; then
  shards=$1
  shift
elif [ -n "${SLURM_ARRAY_TASK_ID:-}" ] &&
     { [ "${SLURM_ARRAY_TASK_MIN:-}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != $((SLURM_ARRAY_TASK_COUNT - 1)) ]; }; then
  die "the array is --array=${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} with ${SLURM_ARRAY_TASK_COUNT} tasks, not 0-(N-1): give N after OUT"
fi
figures=()
for arg in "$@"; do
  [ "$arg" = --no-figures ] || die "unknown argument '$arg' (expected --no-figures)"
  figures=(--no-figures)
done
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || die "SLURM_ARRAY_TASK_ID is not set: submit with sbatch --array=0-(N-1)"
[ -n "$shards" ] || die "the number of shards is unknown: give N after OUT"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "N = '$shards' is not a whole number >= 1"
shard=$SLURM_ARRAY_TASK_ID
[ "$shard" -lt "$shards" ] || die "array task $shard is not a shard of $shards (K runs from 0 to N-1)"
trackline=${TRACKLINE:-trackline}

echo "sweep.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$shard on $(hostname): shard $shard/$shards of $spec into $out/shards/$shard"
mkdir -p "$out/shards"
code=0
"$trackline" sweep "$spec" --shard "$shard/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$out/shards/$shard" "${figures[@]}" || code=$?
if [ "$code" -eq 1 ]; then
  echo "sweep.sbatch: shard $shard/$shards written; some of its runs failed (reasons in $out/shards/$shard/cases.csv)"
  exit 0
fi
exit "$code"
