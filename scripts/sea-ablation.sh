#!/usr/bin/env bash
# The practitioner's scenario (scenarios/ship-mariner-sea.yaml) taken apart: `trackline
# compare` from the ship with its identified design model alone (model error only), then
# adding the current, the waves, the sensor noise and the 10 Hz digital control one at a time,
# and the whole scenario with the controllers fed the course over ground. Prints one markdown
# table per metric (docs/vessels.md, "The practitioner's loop").
# Usage: scripts/sea-ablation.sh [SCENARIO] [OUT_DIR]   (TRACKLINE=path/to/trackline)
set -euo pipefail
T=${TRACKLINE:-build/trackline}; S=${1:-scenarios/ship-mariner-sea.yaml}; out=${2:-out/sea-ablation}
calm=(--set environment.current.speed=0 --set environment.current.speed_sigma=0 --set environment.current.direction_sigma=0
      --set environment.waves.significant_height=0 --set sensors.noise.position=0 --set sensors.noise.heading=0
      --set sensors.noise.yaw_rate=0 --set controller.sample_time=0)
names=("model error only" "+ current" "+ waves" "+ sensor noise" "+ 10 Hz control (the scenario)" "the scenario, course-fed")
args0=("${calm[@]}")
args1=("${calm[@]}" --set environment.current.speed=0.5 --set environment.current.speed_sigma=0.05 --set environment.current.direction_sigma=0.1)
args2=("${args1[@]}" --set environment.waves.significant_height=2)
args3=("${args2[@]}" --set sensors.noise.position=1 --set sensors.noise.heading=0.0035 --set sensors.noise.yaw_rate=0.0005)
args4=()
args5=(--set controller.output=course)
for i in 0 1 2 3 4 5; do
  eval "a=(\"\${args$i[@]}\")"
  "$T" compare "$S" "${a[@]}" --out "$out/$i" --no-figures >/dev/null || exit 1
done
/usr/bin/python3 - "$out" "${names[@]}" <<'PY'
import json, sys
out = sys.argv[1]; names = sys.argv[2:]
ctrl = ["tlc", "ndo-tlc", "fdo-tlc", "los-pid", "ilos-pid"]
for key, label in [("settled_max_abs_y", "max |y_e| after the settling time [m]"), ("iae_y", "IAE y [m s]"),
                   ("tail_max_abs_y", "max |y_e| in the last 10 % [m]"), ("total_rudder_variation", "total rudder variation [rad]")]:
    print(f"\n{label}\n")
    print("| condition | " + " | ".join(json.load(open(f"{out}/0/results.json"))["controllers"][c]["display_name"] for c in ctrl) + " |")
    print("|---|" + "---:|" * len(ctrl))
    for i, n in enumerate(names):
        r = json.load(open(f"{out}/{i}/results.json"))["controllers"]
        print(f"| {n} | " + " | ".join(f"{r[c][key]:.4g}" for c in ctrl) + " |")
PY
