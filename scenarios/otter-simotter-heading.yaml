# MSS's Otter demo (SIMotter.m, MSS 736a3d1, mode 1: the PID heading autopilot's steps) with its
# sensor noise off, run by trackline (issue 23 requirement 7): the Otter USV (docs/vessels.md M53)
# starts at rest heading east in SIMotter's 0.3 m/s current towards 30 degrees, under the constant
# surge force tau_X = 100 N (vessel.otter.surge_force's default); its PID heading autopilot (the
# design model T = 1 s, K = 1/M66, omega_n 1.5 rad/s, zeta 1, T_i = 10/omega_n) and third-order
# reference model (omega_d 1 rad/s, zeta_d 1, |r_d| <= 10 deg/s) are told psi_ref = 0 after
# t = 100 s and -90 deg after 500 s (SIMotter.m:153-155: `t > 100`, the first sample after it at
# h = 0.05 s is 100.05 s). There is no path: it is a manoeuvre,
#
#   trackline manoeuvre heading-steps scenarios/otter-simotter-heading.yaml \
#     --step 100.05:0 --step 500.05:-90 --duration 1000 --out out/otter-heading
#
# Beside MSS's own numbers: docs/vessels.md, "SIMotter reproduced". Format: docs/scenario-format.md.
name: otter-simotter-heading

vessel:
  type: otter                   # 2 m, 55 kg catamaran with a 25 kg payload at (0.05, 0, -0.35) m
initial: {x: 0, y: 0, psi: 1.5707963267948966, r: 0}   # at rest, heading east (SIMotter.m:85, 119)

environment:
  current: {speed: 0.3, direction: 0.5235987755982988}   # V_c 0.3 m/s towards 30 deg (SIMotter.m:65-66)

controller:
  gains: given                  # SIMotter's gains as written (docs/tuning.md: `derived` would change the unset ones)
  omega_n: 1.5                  # [rad/s] SIMotter.m:101
  zeta: 1                       # SIMotter.m:102
  # SIMotter.m:110-112; refModel.m clips r_d alone and keeps a_d (docs/vessels.md, "Heading steps")
  reference: {type: third-order, omega: 1, zeta: 1, max_rate: 0.17453292519943295, at_max_rate: keep-acceleration}

simulation:
  duration: 1000                # [s] SIMotter.m:58
  step: 0.05                    # [s] SIMotter.m:57

output:
  interval: 0.5                 # [s]
