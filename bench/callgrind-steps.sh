#!/usr/bin/env bash
# Instructions per closed-loop RK4 step (paper case 3, step 0.001 s) for each controller, on
# the paper's line and on bench/trackline_run_steps' lawn-mower route (whose first leg is that
# line), counted by callgrind: (I(T2) - I(T1)) / (steps(T2) - steps(T1)), which cancels setup.
# Both durations stay on the first leg, so route / line is the per-step cost of a route.
# Usage: bench/callgrind-steps.sh BUILD_DIR
set -euo pipefail
exe="${1:-build-bench}/bench/trackline_run_steps"
count() {  # controller duration path -> total instructions
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$1" 0.001 "$2" "$3" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
per_step() {  # controller path -> instructions per step
  local i1 i2
  i1=$(count "$1" 2 "$2")
  i2=$(count "$1" 12 "$2")
  echo "($i2 - $i1) / 10000" | bc -l
}
printf '%-10s %12s %12s %12s\n' controller 'line' 'route' 'route/line'
for c in tlc ndo-tlc fdo-tlc los-pid ilos-pid; do
  line=$(per_step "$c" line)
  route=$(per_step "$c" route)
  printf '%-10s %12.1f %12.1f %12.3f\n' "$c" "$line" "$route" "$(echo "$route / $line" | bc -l)"
done
