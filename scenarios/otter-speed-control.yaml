# The Otter USV under a speed controller (issue 23 requirement 4): SIMotter's route and
# current (MSS 736a3d1, mode 2: ALOS on straight legs, sensor noise off), as
# otter-simotter-alos.yaml, but the surge force is a PI's with the hull's drag as
# feed-forward (controller.speed, model.md M77-M79) holding u = 1.5 m/s over ground, where
# SIMotter holds tau_X = 100 N constant (u = 1.29 m/s in still water, changing with the
# current's component along the heading). The PI's integral is a state of the closed loop.
#
#   trackline run scenarios/otter-speed-control.yaml --out out/otter-speed
#
# Measured numbers (speed error after 10 s, saturation): docs/vessels.md, "Speed control".
# Format: docs/scenario-format.md.
name: otter-speed-control

vessel:
  type: otter                   # 2 m, 55 kg catamaran with a 25 kg payload at (0.05, 0, -0.35) m
initial: {x: 0, y: 0, psi: 1.5707963267948966, r: 0}   # at rest, heading east (SIMotter.m:85, 119)

path:
  type: waypoints
  # [north, east] m: SIMotter.m:69-70, with the midpoint of each leg inserted (13 points).
  points: [[0, 0], [0, 100], [0, 200], [75, 200], [150, 200], [150, 75], [150, -50], [25, -50],
           [-100, -50], [-100, 100], [-100, 250], [50, 250], [200, 250]]
  switch_radius: 5              # [m] R_switch (SIMotter.m:81)

environment:
  current: {speed: 0.3, direction: 0.5235987755982988}   # V_c 0.3 m/s towards 30 deg (SIMotter.m:65-66)

controller:
  gains: given                  # SIMotter's gains as written (docs/tuning.md: `derived` would change the unset ones)
  type: alos-pid
  omega_n: 1.5                  # [rad/s] SIMotter.m:101
  zeta: 1                       # SIMotter.m:102
  los: {lookahead: 10, adaptive_gain: 0.001}   # Delta_h 10 m, gamma_h 0.001 (SIMotter.m:76-77)
  reference: {type: los-observer, observer_gain: 0.3}   # LOSobserver.m, K_f (SIMotter.m:82)
  speed:
    type: pi                    # tau_X = d(u_d) + k_p (u_d - u) + k_i z (M77)
    desired: 1.5                # [m/s] u_d over ground
    bandwidth: 1                # [rad/s] omega_s, the loop's double pole (M78)

simulation:
  duration: 1000                # [s] SIMotter.m:58; the route ends at 957 s
  step: 0.05                    # [s] SIMotter.m:57

output:
  interval: 0.5                 # [s]
