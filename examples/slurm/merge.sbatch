#!/bin/bash
# The merge of a Slurm array of trackline sweep shards (examples/slurm/sweep.sbatch): joins
# OUT/shards/0 ... OUT/shards/N-1 into OUT/merged, byte-identical to the unsharded sweep
# (docs/sweep.md). examples/slurm/submit.sh submits it to start after every task of the
# array has succeeded; by hand:
#
#   sbatch --dependency=afterok:JOBID --kill-on-invalid-dep=yes examples/slurm/merge.sbatch OUT N [--no-figures]
#
# Every shard directory is named on the command line (no glob), so one that is missing is an
# error (`trackline merge` exits 66 for a missing directory, 65 for a shard set that does not
# belong together or misses a case) and nothing is written.
#
# Environment: TRACKLINE, the trackline executable (default: `trackline` on PATH).
# Exit status: 0 when OUT/merged is written, including when some runs failed (trackline's
# exit code 1; summary.json counts them, cases.csv has their reasons); trackline's otherwise.
#
#SBATCH --job-name=trackline-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

die() { echo "merge.sbatch: $*" >&2; exit 64; }
[ $# -ge 2 ] || die "usage: sbatch merge.sbatch OUT N [--no-figures]"
out=$1 shards=$2
shift 2
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "N = '$shards' is not a whole number >= 1"
figures=()
for arg in "$@"; do
  [ "$arg" = --no-figures ] || die "unknown argument '$arg' (expected --no-figures)"
  figures=(--no-figures)
done
trackline=${TRACKLINE:-trackline}
dirs=()
for ((k = 0; k < shards; ++k)); do dirs+=("$out/shards/$k"); done

echo "merge.sbatch: job ${SLURM_JOB_ID:-?} on $(hostname): $shards shards of $out into $out/merged"
code=0
"$trackline" merge "${dirs[@]}" --out "$out/merged" "${figures[@]}" || code=$?
if [ "$code" -eq 1 ]; then
  echo "merge.sbatch: $out/merged written; some runs failed (reasons in $out/merged/cases.csv)"
  exit 0
fi
exit "$code"
