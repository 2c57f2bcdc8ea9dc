# The Otter's payload and the current, every controller (issue 23 requirement 9): the shipped
# scenarios/otter-path-following.yaml (SIMotter's route, gains from the vessel) for its first
# 300 s (four legs), with the payload 0, 25 (SIMotter's) or 50 kg and the current off or 0.3 m/s
# towards 30 degrees. controller.model is omitted, so each case's design model is that case's
# Otter's (T = 1 s, K = 1/M66 with its payload at the origin, docs/vessels.md M53k).
#
#   trackline sweep scenarios/sweep-otter-payload.yaml --out out/sweep-otter
#
# Format: docs/sweep.md.
base: otter-path-following.yaml
controllers: [tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid, alos-pid]
set:
  simulation.duration: 300      # [s]
grid:
  vessel.otter.payload_mass: [0, 25, 50]                 # [kg]
  environment.current.speed: [0, 0.3]                    # [m/s]
