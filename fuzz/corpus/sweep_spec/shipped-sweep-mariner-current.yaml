# The practitioner's scenario (ship-mariner-sea.yaml) in a steady current of every speed and
# direction: each controller fed the heading or the course over ground (controller.output),
# 4 speeds x 8 directions (towards N, NE, E, ... clockwise): 64 cases, each run with all five
# controllers; the current's variations off, the waves, noise and 10 Hz control kept.
#
# Run:    trackline sweep scenarios/sweep-mariner-current.yaml --out out/mariner-current
# Tables: /usr/bin/python3 scripts/current-sweep-table.py out/mariner-current
# Results and what they show: docs/vessels.md, "The practitioner's loop". Format: docs/sweep.md.
base: ship-mariner-sea.yaml
controllers: [tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid]
set:
  environment.current.speed_sigma: 0
  environment.current.direction_sigma: 0
grid:
  controller.output: [heading, course]
  environment.current.speed: [0, 0.25, 0.5, 1.0]                        # [m/s]
  environment.current.direction: [0, 0.7854, 1.5708, 2.3562, 3.1416, 3.9270, 4.7124, 5.4978]   # [rad]
