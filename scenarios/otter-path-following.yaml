# The paper's controllers on the Otter USV (issue 23 requirement 8), beside ALOS-PID and
# ILOS-PID: SIMotter's route (MSS 736a3d1, its 13 waypoints) in its 0.3 m/s current towards 30
# degrees, every controller with gains derived from the vessel, not the paper's (docs/vessels.md,
# "The paper's controllers on the Otter"):
#   - k = 1/Delta with Delta = 10 m = 5 boat lengths, MSS's look-ahead Delta_h for the Otter (the
#     paper's k = 0.005 1/m is a 200 m look-ahead for a 5 m/s vessel: on the Otter's 100 m legs
#     it leaves IAE y at 14 268 m s against ILOS-PID's 294);
#   - w_e on the course over ground (controller.output: course, M68): the current's crab angle
#     is then not a cross-track offset;
#   - omega_n 1.5 rad/s and zeta 1, SIMotter's heading autopilot's, shared by the PID;
#   - the FDO's learning rate beta = 10: its adaptive loop sqrt(beta (1 + P22)) = 3.5 rad/s, a
#     third of the shafts' bandwidth 1/T_n = 10 rad/s (the paper's beta = 1000 puts it at 35
#     rad/s, beyond the shafts, and the yaw moment chatters);
#   - the design model is the Otter's own (T = 1 s, K = 1/M66, `controller.model` as `vessel`).
#
#   trackline compare scenarios/otter-path-following.yaml --out out/otter-compare
#
# Format: docs/scenario-format.md.
name: otter-path-following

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
  gains: given                  # the gains below (after SIMotter) as written; docs/tuning.md
  type: fdo-tlc
  k: 0.1                        # [1/m] 1/Delta, Delta = 10 m (SIMotter.m:76)
  output: course                # w_e and LOS's error on the course over ground (M68)
  omega_n: 1.5                  # [rad/s] SIMotter.m:101
  zeta: 1                       # SIMotter.m:102
  fdo: {beta: 10}               # adaptive loop at 3.5 rad/s, a third of the shafts' 10 rad/s
  los: {lookahead: 10, integral_gain: 0.001, adaptive_gain: 0.001}   # SIMotter.m:76-78
  reference: {type: los-observer, observer_gain: 0.3}   # LOSobserver.m, K_f (SIMotter.m:82)

simulation:
  duration: 1000                # [s] SIMotter.m:58
  step: 0.05                    # [s] SIMotter.m:57

output:
  interval: 0.5                 # [s]
