#!/usr/bin/env bash
# Issue 26 requirement 4: the CLI's closed-loop step of paper case 3 against its hand-written
# floor (bench/floor_case3.cpp, the same arithmetic), paired on this machine.
#
# Usage: bench/floor-ratio.sh BUILD_DIR [PAIRS] [CONTROLLER...]
#   BUILD_DIR  a Release build with -DTRACKLINE_BUILD_BENCH=ON and the targets trackline_cli and
#              trackline_floor_case3 built
#   PAIRS      rounds of the four runs below (default 11)
#   CONTROLLER tlc and/or fdo-tlc (default both)
#
# Per step, whole processes: (t(520 s) - t(0.01 s)) / (520 000 - 10) at h = 0.001 s, which
# leaves the start-up (the 0.01 s run) out. t is the CPU time of the process (`perf stat -e
# task-clock`, or /usr/bin/time's user + system seconds without perf), pinned to core 0. One
# round runs the CLI's two and the floor's two alternately (CLI 520 s, floor 520 s, CLI 0.01 s,
# floor 0.01 s), so that a slow spell of this virtual machine (its clock drifts by up to 1.35x
# over minutes, docs/performance.md) reaches both sides of a pair; the ratio is taken per
# round. The CLI writes the least it can: no figures, and a trajectory of the first and last
# rows only (output.interval = the duration), so that neither run is timing its CSV.
# Printed: each side's median ns a step, the median (min-max) of the per-round ratio CLI /
# floor, the CLI's start-up (median CPU ms of its 0.01 s run), and whether the ITAE w_e of the
# two agree to 1e-14 relative.
set -euo pipefail
build="${1:?usage: bench/floor-ratio.sh BUILD_DIR [PAIRS] [CONTROLLER...]}"
pairs="${2:-11}"
shift 2 2>/dev/null || shift $#
controllers=("$@")
[ ${#controllers[@]} -eq 0 ] && controllers=(tlc fdo-tlc)
here="$(cd "$(dirname "$0")" && pwd)"
scenario="$here/../scenarios/paper-case3.yaml"
cli="$build/trackline"
floor="$build/bench/trackline_floor_case3"
for exe in "$cli" "$floor"; do
  [ -x "$exe" ] || { echo "floor-ratio.sh: $exe is missing (build trackline_cli and trackline_floor_case3)" >&2; exit 66; }
done
h=0.001
long=520
short=0.01
steps_long=520000
steps_short=10
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

if command -v perf >/dev/null && perf stat -x, -e task-clock true >/dev/null 2>&1; then
  clock="perf stat -e task-clock"
  cpu_ms() {  # command... -> CPU ms of the process
    perf stat -x, -e task-clock -o "$out/stat" taskset -c 0 "$@" >/dev/null 2>"$out/stderr"
    awk -F, '/task-clock/ {print $1}' "$out/stat"
  }
else
  clock="/usr/bin/time user + system"
  cpu_ms() {
    /usr/bin/time -f '%U %S' -o "$out/stat" taskset -c 0 "$@" >/dev/null 2>"$out/stderr"
    awk '{printf "%.3f\n", 1000 * ($1 + $2)}' "$out/stat"
  }
fi
cli_args() {  # controller duration -> the CLI's command line, one word a line
  printf '%s\n' "$cli" run "$scenario" --set controller.type="$1" --set simulation.step=$h \
    --set simulation.duration="$2" --set output.interval="$2" --no-figures --out "$out/run"
}
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
range() { sort -g | awk 'NR == 1 {lo = $1} {hi = $1} END {printf "%.3f-%.3f", lo, hi}'; }

echo "== machine: $(lscpu | sed -n 's/^Model name: *//p'), $(grep -m1 'cpu MHz' /proc/cpuinfo | sed 's/.*: //') MHz, $(nproc) cores; clock: $clock, taskset -c 0; $pairs rounds"
printf '%-8s %12s %12s %24s %14s %14s %s\n' controller 'CLI ns/step' 'floor ns/step' 'CLI/floor median (range)' 'CLI start ms' 'floor start ms' 'ITAE w_e CLI | floor'
for c in "${controllers[@]}"; do
  : >"$out/cli" ; : >"$out/floor"; : >"$out/ratio"; : >"$out/start"; : >"$out/fstart"
  for ((i = 0; i < pairs; ++i)); do
    mapfile -t cmd_long < <(cli_args "$c" $long)
    mapfile -t cmd_short < <(cli_args "$c" $short)
    a=$(cpu_ms "${cmd_long[@]}")
    b=$(cpu_ms "$floor" "$c" $h $long)
    a0=$(cpu_ms "${cmd_short[@]}")
    b0=$(cpu_ms "$floor" "$c" $h $short)
    awk -v a="$a" -v a0="$a0" -v b="$b" -v b0="$b0" -v n=$((steps_long - steps_short)) -v cf="$out/cli" \
      -v ff="$out/floor" -v rf="$out/ratio" 'BEGIN {
        x = 1e6 * (a - a0) / n; y = 1e6 * (b - b0) / n
        printf "%.2f\n", x >> cf; printf "%.2f\n", y >> ff; printf "%.4f\n", x / y >> rf }'
    echo "$a0" >>"$out/start"
    echo "$b0" >>"$out/fstart"
  done
  # The results, once more outside the timing: the CLI's summary and the floor's 17 digits.
  "${cmd_long[@]}" >/dev/null 2>&1
  itae_cli=$(sed -n 's/.*"itae_we": \([^,]*\),.*/\1/p' "$out/run/summary.json")
  itae_floor=$("$floor" "$c" $h $long | awk '$1 == "itae_we" {print $2}')
  same=$(awk -v a="$itae_cli" -v b="$itae_floor" 'BEGIN {d = a - b; if (d < 0) d = -d; print (d <= 1e-14 * (a < 0 ? -a : a)) ? "equal to 1e-14" : "DIFFER"}')
  printf '%-8s %12.1f %12.1f %24s %14.1f %14.1f %s\n' "$c" "$(median <"$out/cli")" "$(median <"$out/floor")" \
    "$(median <"$out/ratio") ($(range <"$out/ratio"))" "$(median <"$out/start")" "$(median <"$out/fstart")" \
    "$itae_cli | $itae_floor ($same)"
done
