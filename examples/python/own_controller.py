#!/usr/bin/python3
"""Your own controller in trackline's loop: a sliding-mode law written in Python, compared with
LOS-PID and FDO-TLC on a shipped route, and plotted.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/own_controller.py \
        --scenario scenarios/route-lawn-mower-fillets.yaml --out own.png

The law implements trackline's controller protocol (docs/python.md, "Your own controller"):
``update(m) -> rudder [rad]``, called every controller.sample_time with a
trackline.ControllerInput ``m``, the same sensed errors the built-in controllers see. The
loop applies the scenario's delay and rudder limits to its command and scores it with the same
metrics; trackline.compare runs it beside the registered controllers.
"""

import argparse
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt  # noqa: E402

import trackline  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


class SlidingMode:
    """Sliding-mode path following on the Nomoto model T r' + r = K delta.

    The error e = psi_e + atan(y / Delta) (the heading error from a line-of-sight angle with
    lookahead Delta [m]) has the rate e' = r + Delta U sin(psi_e) / (Delta^2 + y^2) - kappa U;
    on the surface s = e' + lambda e the command
        delta = (r + T (-lambda e' - k s - eta tanh(s / phi))) / K
    makes s' = -k s - eta tanh(s / phi) on the design model (the tanh a boundary layer of width
    phi, against chattering). eta must exceed the yaw disturbance the model leaves out (the
    route's case-3 sea: |eta(t)| <= 0.5 rad/s^2). Stateless: reset() and on_path_switch() are
    not needed.
    """

    name = "smc"
    display_name = "Sliding mode (Python)"

    def __init__(self, K, T, U, lookahead=60.0, lam=0.8, k=1.5, eta=0.6, phi=0.02):
        self.K, self.T, self.U = K, T, U
        self.lookahead, self.lam, self.k, self.eta, self.phi = lookahead, lam, k, eta, phi

    def update(self, m):
        d = self.lookahead
        e = m.heading_error + math.atan(m.cross_track / d)
        e_rate = m.yaw_rate + d * self.U * math.sin(m.heading_error) / (d * d + m.cross_track ** 2) \
            - m.curvature * self.U
        s = e_rate + self.lam * e
        wanted = -self.lam * e_rate - self.k * s - self.eta * math.tanh(s / self.phi)
        return (m.yaw_rate + self.T * wanted) / self.K


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=str(ROOT / "scenarios" / "route-lawn-mower-fillets.yaml"))
    parser.add_argument("--sample-time", type=float, default=0.05, help="controller.sample_time [s]")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a scenario override, as the CLI's --set (repeatable)")
    parser.add_argument("--out", default="own_controller.png", help="the PNG to write")
    args = parser.parse_args(argv)

    # A controller outside the library runs sampled: every controller here runs at the same rate.
    scenario = trackline.Scenario.from_file(args.scenario).with_overrides(
        [f"controller.sample_time={args.sample_time}", *args.set])
    model = scenario.resolved_controller().model  # the design model (K, T, alpha, speed)
    smc = SlidingMode(model.K, model.T, model.speed)
    results = trackline.compare(scenario, controllers=["los-pid", "fdo-tlc", smc], jobs=2)

    fig, (route, error, rudder) = plt.subplots(1, 3, figsize=(16, 5.5), width_ratios=[1, 1.2, 1.2])
    if scenario.path.type == "waypoints":
        north, east = zip(*scenario.path.points)
        route.plot(east, north, "k--", lw=1, label="route")
    for name, result in results.items():
        t = result.trajectory
        route.plot(t.y_m, t.x_m, lw=1.2, label=f"{result.display_name} (IAE y {result.metrics['iae_y']:.4g} m s)")
        error.plot(t.t_s, t.cross_track_m, lw=1, label=result.display_name)
        rudder.plot(t.t_s, [math.degrees(d) for d in t.rudder_rad], lw=0.8, label=result.display_name)
        print(f"{name}: {result.status}, itae_we = {result.metrics['itae_we']!r}, iae_y = {result.metrics['iae_y']!r}, "
              f"max |rudder| = {result.metrics['max_abs_rudder']!r} rad")
    route.set(xlabel="y, east [m]", ylabel="x, north [m]", title=scenario.name, aspect="equal")
    route.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    error.set(xlabel="t [s]", ylabel="cross-track error [m]", title="cross-track error")
    rudder.set(xlabel="t [s]", ylabel="rudder [deg]", title="rudder applied")
    for axes in (error, rudder):
        axes.grid(True, lw=0.3)
        axes.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")
    return 0 if results["smc"].status == "converged" else 1


if __name__ == "__main__":
    sys.exit(main())
