#!/usr/bin/env bash
# Instructions per closed-loop RK4 step (paper case 3, step 0.001 s) for each controller,
# counted by callgrind: (I(T2) - I(T1)) / (steps(T2) - steps(T1)), which cancels setup.
#
# Usage: bench/callgrind-steps.sh BUILD_DIR [VESSEL...]
#   one vessel (nomoto, the default, mariner or container): its step on the paper's line and on
#     bench/trackline_run_steps' lawn-mower route (whose first leg is that line), and route /
#     line. Both durations stay on the first leg, so route / line is the per-step cost of a route.
#   several vessels: the step on the line for each, and each one's ratio to the first vessel's
#     (e.g. `nomoto mariner container`: Mariner / Nomoto and container / Nomoto). A ship runs
#     with the design model and gains of bench/run_steps.cpp, at the same step as the Nomoto
#     vessel, so that the ratio compares the same work per step.
set -euo pipefail
exe="${1:-build-bench}/bench/trackline_run_steps"
shift || true
vessels=("$@")
[ ${#vessels[@]} -eq 0 ] && vessels=(nomoto)
count() {  # controller duration path vessel -> total instructions
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$1" 0.001 "$2" "$3" "$4" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
per_step() {  # controller path vessel -> instructions per step
  local i1 i2
  i1=$(count "$1" 2 "$2" "$3")
  i2=$(count "$1" 12 "$2" "$3")
  echo "($i2 - $i1) / 10000" | bc -l
}
controllers=(tlc ndo-tlc fdo-tlc los-pid ilos-pid)
if [ ${#vessels[@]} -eq 1 ]; then
  v="${vessels[0]}"
  printf '%-10s %12s %12s %12s   (%s)\n' controller 'line' 'route' 'route/line' "$v"
  for c in "${controllers[@]}"; do
    line=$(per_step "$c" line "$v")
    route=$(per_step "$c" route "$v")
    printf '%-10s %12.1f %12.1f %12.3f\n' "$c" "$line" "$route" "$(echo "$route / $line" | bc -l)"
  done
else
  printf '%-10s' controller
  printf ' %12s' "${vessels[0]}"
  for v in "${vessels[@]:1}"; do printf ' %12s %18s' "$v" "$v/${vessels[0]}"; done
  printf '   (instructions per step on the line)\n'
  for c in "${controllers[@]}"; do
    base=$(per_step "$c" line "${vessels[0]}")
    printf '%-10s %12.1f' "$c" "$base"
    for v in "${vessels[@]:1}"; do
      n=$(per_step "$c" line "$v")
      printf ' %12.1f %18.3f' "$n" "$(echo "$n / $base" | bc -l)"
    done
    printf '\n'
  done
fi
