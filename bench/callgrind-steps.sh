#!/usr/bin/env bash
# Instructions per closed-loop RK4 step (paper case 3, step 0.001 s) for each controller,
# counted by callgrind: (I(T2) - I(T1)) / (steps(T2) - steps(T1)), which cancels setup.
# Usage: bench/callgrind-steps.sh BUILD_DIR
set -euo pipefail
exe="${1:-build-bench}/bench/trackline_run_steps"
count() {  # controller duration -> total instructions
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$1" 0.001 "$2" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
printf '%-8s %14s\n' controller 'instr/step'
for c in tlc ndo-tlc fdo-tlc; do
  i1=$(count "$c" 2) i2=$(count "$c" 12)
  printf '%-8s %14.1f\n' "$c" "$(echo "($i2 - $i1) / 10000" | bc -l)"
done
