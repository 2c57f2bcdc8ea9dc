#!/usr/bin/env bash
# Byte identity of trackline's outputs across runs, build types and thread counts (issue 4,
# item 8). Builds the CLI in Release (-O3) and runs the same commands with it and with the CLI of
# a second build of other flags (the Makefile gives the ASan + UBSan build at -O1, which CI then
# runs the suite with: one build serves both checks), each binary twice, and compares every CSV, JSON, Markdown and MAT file with `cmp` against the
# first Release run (run and sweep write their MAT files too, --format both):
#   - run: the three paper cases (scenarios/paper-case{1,2,3}.yaml), each controller;
#   - sweep: tests/cli/fixtures/sweep_mc.yaml (12 cases x 3 controllers) with --jobs 1, 2, 3;
#   - reproduce --no-figures with --jobs 1 and 4.
# Figures are left out: gnuplot's PNG/SVG are not trackline's numbers, and the .gp scripts
# name their output directory.
#
# Usage: scripts/check-determinism.sh [RELEASE_DIR [SECOND_DIR]]   (defaults: build, build-sanitize;
# SECOND_DIR/trackline must be built already, `make test-determinism` builds it)
# Environment: JOBS (build parallelism, default nproc), WORK (scratch directory, default
# RELEASE_DIR/determinism; emptied first).
# Exit status: 0 when everything is identical; 1 with the differing files listed; 2 when a
# build or a run fails.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
release_dir="${1:-build}"
second_dir="${2:-build-sanitize}"
jobs="${JOBS:-$(nproc)}"
cd "$root"
work="${WORK:-$release_dir/determinism}"
started=$SECONDS

build() {  # build DIR TYPE
  echo "== configuring and building the CLI in $1 ($2)"
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE="$2" >/dev/null || exit 2
  cmake --build "$1" --target trackline_cli -j "$jobs" >/dev/null || exit 2
}
build "$release_dir" Release
if [[ ! -x "$second_dir/trackline" ]]; then
  echo "error: $second_dir/trackline is not built (make test-determinism builds it)" >&2
  exit 2
fi
second_flags=$(sed -n 's/^CMAKE_CXX_FLAGS:STRING=//p' "$second_dir/CMakeCache.txt" 2>/dev/null || true)
echo "== the second build: $second_dir (${second_flags:-default flags})"

rm -rf "$work"
mkdir -p "$work"

# Every output directory belongs to a group; all members of a group must be byte-identical
# to the group's first member (Release, first repetition).
declare -A reference=()
declare -a members=()
declare -a member_group=()

tl() {  # tl BINARY ARGS...: one command, output kept in $work/log; any failure stops the check
  local exe="$1"
  shift
  local status=0
  "$exe" "$@" >>"$work/log" 2>&1 || status=$?
  if [[ $status -ne 0 ]]; then
    echo "error: '$exe $*' failed (exit $status); see $work/log" >&2
    exit 2
  fi
}

add_member() {  # add_member GROUP DIR
  members+=("$2")
  member_group+=("$1")
  [[ -n "${reference[$1]:-}" ]] || reference[$1]="$2"
}

echo "== running"
for build_name in release second; do
  if [[ $build_name == release ]]; then exe="$release_dir/trackline"; else exe="$second_dir/trackline"; fi
  for repetition in 1 2; do
    out="$work/$build_name-$repetition"
    for k in 1 2 3; do
      for controller in tlc ndo-tlc fdo-tlc; do
        dir="$out/run-case$k-$controller"
        tl "$exe" run "scenarios/paper-case$k.yaml" --set controller.type=$controller --format both --out "$dir"
        add_member "run-case$k-$controller" "$dir"
      done
    done
    for sweep_jobs in 1 2 3; do
      dir="$out/sweep-jobs$sweep_jobs"
      tl "$exe" sweep tests/cli/fixtures/sweep_mc.yaml --jobs $sweep_jobs --out "$dir" --no-figures --format both
      add_member sweep "$dir"
    done
    for reproduce_jobs in 1 4; do
      dir="$out/reproduce-jobs$reproduce_jobs"
      tl "$exe" reproduce --jobs $reproduce_jobs --no-figures --out "$dir"
      add_member reproduce "$dir"
    done
  done
done

# manifest.json is left out: it records the command line and the times by design; the files
# it lists are compared here, and with them the hashes it holds.
compared_files() {  # the compared files of DIR, relative, sorted
  (cd "$1" && find . -type f \( -name '*.csv' -o -name '*.json' -o -name '*.md' -o -name '*.mat' \) ! -name manifest.json | LC_ALL=C sort)
}

echo "== comparing"
differ=()
compared=0
for i in "${!members[@]}"; do
  dir="${members[$i]}"
  ref="${reference[${member_group[$i]}]}"
  [[ "$dir" == "$ref" ]] && continue
  if [[ "$(compared_files "$ref")" != "$(compared_files "$dir")" ]]; then
    differ+=("${dir#"$work"/} (its set of files differs from ${ref#"$work"/})")
    continue
  fi
  while IFS= read -r file; do
    compared=$((compared + 1))
    cmp -s "$ref/$file" "$dir/$file" || differ+=("${dir#"$work"/}/${file#./} differs from ${ref#"$work"/}/${file#./}")
  done < <(compared_files "$ref")
done
[[ $compared -gt 0 ]] || { echo "error: nothing was compared" >&2; exit 2; }

elapsed=$((SECONDS - started))
if [[ ${#differ[@]} -gt 0 ]]; then
  echo "determinism check FAILED: ${#differ[@]} of $compared files differ:" >&2
  printf '  %s\n' "${differ[@]}" >&2
  exit 1
fi
echo "determinism check passed: $compared files byte-identical to the first Release run" \
     "(${#members[@]} output directories, Release and the second build, 2 repetitions, --jobs 1/2/3 and 1/4) in ${elapsed} s"
