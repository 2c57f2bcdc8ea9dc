#!/usr/bin/env python3
"""Tables of a current sweep (scenarios/sweep-mariner-current.yaml): for each controller.output
(if varied), current speed and controller, the worst over the current's directions of a metric
of cases.csv.

Usage: /usr/bin/python3 scripts/current-sweep-table.py OUT_DIR [METRIC ...]
(default metrics: tail_max_abs_y, settled_max_abs_y, iae_y). Standard library only."""
import csv
import sys
from collections import defaultdict

out = sys.argv[1]
metrics = sys.argv[2:] or ["tail_max_abs_y", "settled_max_abs_y", "iae_y"]
names = {"tlc": "TLC", "ndo-tlc": "NDO-TLC", "fdo-tlc": "FDO-TLC", "los-pid": "LOS-PID", "ilos-pid": "ILOS-PID"}
with open(f"{out}/cases.csv", newline="") as f:
    rows = list(csv.DictReader(f))
controllers = list(dict.fromkeys(r["controller"] for r in rows))
speeds = sorted({float(r["environment.current.speed"]) for r in rows})
outputs = list(dict.fromkeys(r.get("controller.output", "heading") for r in rows))
for metric in metrics:
    worst = defaultdict(float)
    failed = defaultdict(int)
    for r in rows:
        key = (r.get("controller.output", "heading"), float(r["environment.current.speed"]), r["controller"])
        if r["status"] == "non_finite" or r[metric] in ("", "nan"):
            failed[key] += 1
            continue
        worst[key] = max(worst[key], float(r[metric]))
    print(f"\nworst {metric} over the directions\n")
    print("| fed | current [m/s] | " + " | ".join(names.get(c, c) for c in controllers) + " |")
    print("|---|---:|" + "---:|" * len(controllers))
    for o in outputs:
        for v in speeds:
            cells = [f"{worst[(o, v, c)]:.4g}" + (f" ({failed[(o, v, c)]} failed)" if failed[(o, v, c)] else "")
                     for c in controllers]
            print(f"| {o} | {v:g} | " + " | ".join(cells) + " |")
