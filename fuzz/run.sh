#!/usr/bin/env bash
# Runs each libFuzzer target of BUILD_DIR for SECONDS on a working copy of its committed
# corpus (BUILD_DIR/fuzz-work/<target>), so fuzz/corpus only grows deliberately; both
# targets at once (TARGETS="a b" for some), pinned to CPUs 0 and 1 when taskset exists. Crash, timeout and OOM
# inputs land in BUILD_DIR/fuzz-work/artifacts/<target>/. Prints libFuzzer's final stats line.
#   fuzz/run.sh BUILD_DIR SECONDS
set -euo pipefail
build=${1:?usage: fuzz/run.sh BUILD_DIR SECONDS}
seconds=${2:?usage: fuzz/run.sh BUILD_DIR SECONDS}
here=$(cd "$(dirname "$0")" && pwd)
work=$build/fuzz-work
targets=(${TARGETS:-scenario_parser controller_step sweep_spec merge_input json_reader})
pids=()
cpu=0
for t in "${targets[@]}"; do
  rm -rf "$work/$t" "$work/artifacts/$t"
  mkdir -p "$work/$t" "$work/artifacts/$t"
  cp "$here/corpus/$t/"* "$work/$t/"
  dict=()
  [ -f "$here/$t.dict" ] && dict=("-dict=$here/$t.dict")
  pin=()
  command -v taskset >/dev/null && pin=(taskset -c "$cpu")
  "${pin[@]}" "$build/fuzz/trackline_fuzz_$t" "$work/$t" "${dict[@]}" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/artifacts/$t/" \
    >"$work/$t.log" 2>&1 &
  pids+=($!)
  cpu=$(( (cpu + 1) % $(nproc) ))
done
status=0
for i in "${!targets[@]}"; do
  t=${targets[$i]}
  if ! wait "${pids[$i]}"; then status=1; echo "== $t: FINDING (see $work/$t.log, $work/artifacts/$t/)"; fi
  echo "== $t: $(grep -E '^#[0-9]+' "$work/$t.log" | tail -1)"
  grep -E '^stat::' "$work/$t.log" || true
  echo "   corpus: $(ls "$work/$t" | wc -l) files, $(du -sk "$work/$t" | cut -f1) KiB"
done
exit $status
