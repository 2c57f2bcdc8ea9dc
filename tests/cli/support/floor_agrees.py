#!/usr/bin/env python3
"""Checks that bench/floor_case3.cpp, the hand-written floor of paper case 3's step, computes
what `trackline run` computes (issue 26, requirement 4: "ITAE identical to 1e-14"): the ITAE
w_e, IAE y and ITAE y of the CLI's summary.json against the floor's 17 digits, each to 1e-14
relative.

Usage: floor_agrees.py TRACKLINE FLOOR SCENARIO CONTROLLER STEP_S DURATION_S WORK_DIR
Exit 0 and one line per value when all agree; 1 with the values otherwise. Standard library only.
"""
import json
import pathlib
import subprocess
import sys

TOLERANCE = 1e-14


def main():
    cli, floor, scenario, controller, step, duration, work = sys.argv[1:8]
    out = pathlib.Path(work) / controller
    subprocess.run([cli, "run", scenario, "--set", f"controller.type={controller}", "--set",
                    f"simulation.step={step}", "--set", f"simulation.duration={duration}", "--set",
                    f"output.interval={duration}", "--no-figures", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    summary = json.loads((out / "summary.json").read_text())
    printed = subprocess.run([floor, controller, step, duration], check=True, capture_output=True,
                             text=True).stdout
    floor_values = dict(line.split(" ", 1) for line in printed.splitlines())
    if int(floor_values["steps"]) != summary["steps"]:
        print(f"steps: CLI {summary['steps']}, floor {floor_values['steps']}")
        return 1
    failed = False
    for key in ("itae_we", "iae_y", "itae_y"):
        a, b = float(summary[key]), float(floor_values[key])
        relative = abs(a - b) / abs(a)
        print(f"{controller} {key}: CLI {a!r}, floor {b!r}, relative difference {relative:.3g}")
        failed = failed or not relative <= TOLERANCE
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
