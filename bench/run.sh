#!/usr/bin/env bash
# make bench: Google Benchmark pinned to core 0 (medians of 5 repetitions), instructions per
# step from callgrind (repeatable), and `trackline reproduce` end to end with hyperfine.
# Usage: bench/run.sh BUILD_DIR
set -euo pipefail
build="${1:-build}"
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(g++ --version | head -1)"
echo "== Google Benchmark (taskset -c 0, median of 5)"
taskset -c 0 "$build/bench/trackline_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_display_aggregates_only=true 2>&1 | grep -E "Benchmark|median|----"
echo "== callgrind: instructions per closed-loop RK4 step (paper case 3, h = 0.001 s), line and route"
"$(dirname "$0")/callgrind-steps.sh" "$build"
echo "== callgrind: the ships' step against the Nomoto vessel's, same controller, on the line"
"$(dirname "$0")/callgrind-steps.sh" "$build" nomoto mariner container
echo "== trackline reproduce end to end (taskset -c 0, --jobs 1; and both cores)"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
hyperfine --style basic --warmup 1 --runs 5 \
  "taskset -c 0 $build/trackline reproduce --jobs 1 --no-figures --out $out/a" \
  "$build/trackline reproduce --no-figures --out $out/b" \
  "$build/trackline reproduce --out $out/c"
