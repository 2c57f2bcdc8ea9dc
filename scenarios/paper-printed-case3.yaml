# Qiu et al. (2018), section 5, case 3: eta(t) = 0.2 sin(0.1 t) + 0.3 sin(0.3 t), paper eq. 66.
# The LanXin USV starts 300 m off the track line (the x axis) and must converge onto it.
#
# This file uses the parameter values the paper PRINTS where they differ from trackline's
# defaults, which do not reproduce the paper's own Table 2 (docs/reproduction.md, gaps 8-9):
#   - FDO-TLC: fdo.epsilon = 4 1/s (the default 1.6 is calibrated to Table 2);
#   - NDO-TLC: the paper prints omega_n = 2 rad/s; run it with
#       --set controller.type=ndo-tlc --set controller.omega_n=2
#     (omega_n stays 3 here because TLC and FDO-TLC use 3 in the paper).
# Keys not written here keep trackline's defaults (see `trackline defaults`), including the
# readings for values the paper does not print (controller.sold_time_constant 2.3885 s,
# simulation.duration 520 s).
# controller.model is omitted: the design model equals the vessel, as in the paper.
# The paper's comparison: --set controller.type=tlc | ndo-tlc | fdo-tlc.
# Format: docs/scenario-format.md.
name: paper-printed-case3

vessel: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}   # [1/s, s, s^2, m/s] paper section 5, Table 1
initial: {x: 0, y: 300, psi: 0, r: 0}                  # [m, m, rad, rad/s] paper Table 1
path: {x0: 0, y0: 0, course: 0}                        # the x axis, paper Figure 1

disturbance:                 # case 3, paper eq. 66: eta(t) = 0.2 sin(0.1 t) + 0.3 sin(0.3 t) [rad/s^2]
  constant: 0
  sine:
    - {amplitude: 0.2, frequency: 0.1, phase: 0}
    - {amplitude: 0.3, frequency: 0.3, phase: 0}

controller:
  gains: given                 # the printed values below with the defaults beside them, as printed (docs/tuning.md)
  type: fdo-tlc                # the paper's proposed controller
  k: 0.005                     # [1/m] guidance gain, paper section 5
  zeta: 0.7                    # [-] PD-eigenvalue damping, paper section 5
  ndo: {gain: 1}               # [1/s] NDO-TLC's observer gain c, paper section 5
  fdo:
    epsilon: 4                 # [1/s] observer gain as printed in paper section 5
    beta: 1000                 # [-] learning rate, paper section 5
    lyapunov_weight: 1         # [-] Q = I, paper section 5
    membership_width: 1        # Gaussian memberships, paper eq. 63
    membership_spacing: 0.1
