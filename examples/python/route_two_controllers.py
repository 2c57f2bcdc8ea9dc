#!/usr/bin/python3
"""Runs a waypoint route with two controllers from Python and plots them with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/route_two_controllers.py \
        --scenario scenarios/route-lawn-mower.yaml --controllers fdo-tlc los-pid --out route.png

The scenario is read by the CLI's reader (trackline.Scenario.from_file); trackline.compare runs it
with each controller on its own thread; the figure shows the tracks over the route's waypoints
(north up, east to the right) and the cross-track error against time.
"""

import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt  # noqa: E402

import trackline  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=str(ROOT / "scenarios" / "route-lawn-mower.yaml"))
    parser.add_argument("--controllers", nargs=2, default=["fdo-tlc", "los-pid"], metavar="NAME")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a scenario override, as the CLI's --set (repeatable)")
    parser.add_argument("--out", default="route.png", help="the PNG to write")
    args = parser.parse_args(argv)

    scenario = trackline.Scenario.from_file(args.scenario).with_overrides(args.set)
    results = trackline.compare(scenario, controllers=args.controllers, jobs=2)

    fig, (route, error) = plt.subplots(1, 2, figsize=(12, 5.5), width_ratios=[1, 1.4])
    if scenario.path.type == "waypoints":
        north, east = zip(*scenario.path.points)
        route.plot(east, north, "k--", lw=1, label="route")
        route.plot(east, north, "ko", ms=3)
    for name, result in results.items():
        t = result.trajectory
        label = f"{result.display_name} (ITAE w_e {result.metrics['itae_we']:.4g})"
        route.plot(t.y_m, t.x_m, lw=1.2, label=label)
        error.plot(t.t_s, t.cross_track_m, lw=1, label=result.display_name)
        print(f"{name}: {result.status}, itae_we = {result.metrics['itae_we']!r}, "
              f"max |rudder| = {result.metrics['max_abs_rudder']!r} rad")
    if scenario.path.type == "waypoints":  # the route's extent; the run continues past its end
        margin = 0.15 * max(max(north) - min(north), max(east) - min(east))
        route.set_xlim(min(east) - margin, max(east) + margin)
        route.set_ylim(min(north) - margin, max(north) + margin)
    route.set(xlabel="y, east [m]", ylabel="x, north [m]", title=scenario.name, aspect="equal")
    route.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    error.set(xlabel="t [s]", ylabel="cross-track error [m]", title="cross-track error")
    error.grid(True, lw=0.3)
    error.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
