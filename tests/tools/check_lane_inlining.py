#!/usr/bin/env python3
"""The batch engine's instruction-set entries inline every function that takes lanes.

sim/batch.hpp compiles its AVX2 and AVX-512F entries with `[[gnu::target(...), gnu::flatten]]`
so that everything they run is inlined and compiled for their set. A function of the in-place
lane types (core/lanes.hpp: Lanes<4, LaneMath::avx>, Lanes<8, LaneMath::avx512f>) left out of
line is baseline code, and an entry calling it passes the vectors where baseline code does not
look for them: wrong numbers, silently (GCC 12 once left the Mariner's derivative out of line
as an IPA-SRA clone; tests/unit/test_batch.cpp caught it). This check reads the symbols of the
objects of the per-vessel batch units (src/sim/batch_vessel.cpp.in) and fails on any function
of those lane types defined there besides the entries themselves and the closed loop's
seen_by_controller (out of line on purpose and never called for lanes: runs_in_lanes requires
exact sensors). Usage: check_lane_inlining.py OBJECT... (the library's objects; those of the
batch units are picked out by name)."""
import subprocess
import sys

IN_PLACE = ("(trackline::LaneMath)2>", "(trackline::LaneMath)3>")
ALLOWED = ("trackline::detail::run_lanes_avx2<", "trackline::detail::run_lanes_avx512<", "::seen_by_controller(")


def main(objects):
    units = [o for o in objects if "batch_vessel_" in o]
    if not units:
        print("check_lane_inlining.py: no batch_vessel_* object among the arguments", file=sys.stderr)
        return 2
    bad = []
    for unit in units:
        out = subprocess.run(["nm", "-C", "--defined-only", unit], check=True, capture_output=True, text=True).stdout
        for line in out.splitlines():
            parts = line.split(" ", 2)
            if len(parts) < 3 or parts[1] not in ("t", "T", "W", "w"):
                continue
            name = parts[2]
            if any(t in name for t in IN_PLACE) and not any(a in name for a in ALLOWED):
                bad.append(f"{unit}: {name}")
    for b in bad:
        print("out of line:", b)
    print(f"{len(units)} batch units, {len(bad)} out-of-line functions of the in-place lane types")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
