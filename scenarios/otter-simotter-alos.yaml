# MSS's Otter demo (SIMotter.m, MSS 736a3d1, mode 2: ALOS on straight legs) with its
# sensor noise off, run by trackline (issue 23 requirement 7): the Otter USV (docs/vessels.md M53)
# follows SIMotter's waypoints, densified as addIntermediateWaypoints(wpt, 2) does, in its
# 0.3 m/s current towards 30 degrees, with SIMotter's PID heading autopilot (the design model
# T = 1 s, K = 1/M66, omega_n 1.5 rad/s, zeta 1, T_i = 10/omega_n), its LOS observer (K_f 0.3)
# and the constant surge force tau_X = 100 N (vessel.otter.surge_force's default).
#
#   trackline run scenarios/otter-simotter-alos.yaml --out out/otter-alos
#
# Beside MSS's own numbers (switch times, |y_e| per leg): docs/vessels.md, "SIMotter reproduced".
# Format: docs/scenario-format.md.
name: otter-simotter-alos

vessel:
  type: otter                   # 2 m, 55 kg catamaran with a 25 kg payload at (0.05, 0, -0.35) m
initial: {x: 0, y: 0, psi: 1.5707963267948966, r: 0}   # at rest, heading east (SIMotter.m:85, 119)

path:
  type: waypoints
  # [north, east] m: SIMotter.m:69-70, with the midpoint of each leg inserted (13 points).
  points: [[0, 0], [0, 100], [0, 200], [75, 200], [150, 200], [150, 75], [150, -50], [25, -50],
           [-100, -50], [-100, 100], [-100, 250], [50, 250], [200, 250]]
  switch_radius: 5              # [m] R_switch (SIMotter.m:81); model.md M74 compares the rules

environment:
  current: {speed: 0.3, direction: 0.5235987755982988}   # V_c 0.3 m/s towards 30 deg (SIMotter.m:65-66)

controller:
  gains: given                  # SIMotter's gains as written (docs/tuning.md: `derived` would change the unset ones)
  type: alos-pid
  omega_n: 1.5                  # [rad/s] SIMotter.m:101
  zeta: 1                       # SIMotter.m:102
  los: {lookahead: 10, adaptive_gain: 0.001}   # Delta_h 10 m, gamma_h 0.001 (SIMotter.m:76-77)
  reference: {type: los-observer, observer_gain: 0.3}   # LOSobserver.m, K_f (SIMotter.m:82)

simulation:
  duration: 1000                # [s] SIMotter.m:58
  step: 0.05                    # [s] SIMotter.m:57

output:
  interval: 0.5                 # [s]
