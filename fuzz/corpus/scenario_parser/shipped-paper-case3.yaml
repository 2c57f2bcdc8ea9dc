# Qiu et al. (2018), section 5, case 3: eta(t) = 0.2 sin(0.1 t) + 0.3 sin(0.3 t), paper eq. 66.
# The LanXin USV starts 300 m off the track line (the x axis) and must converge onto it.
#
# Keys not written here keep trackline's defaults (see `trackline defaults`): the values the
# paper prints and, where it prints none or one that does not reproduce Table 2, the readings
# of docs/reproduction.md (controller.sold_time_constant 2.3885 s, simulation.duration 520 s,
# controller.omega_n 3 rad/s for NDO-TLC too, controller.fdo.epsilon 1.6 1/s).
# controller.model is omitted: the design model equals the vessel, as in the paper.
# The paper's comparison: --set controller.type=tlc | ndo-tlc | fdo-tlc.
# Format: docs/scenario-format.md.
name: paper-case3

vessel: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}   # [1/s, s, s^2, m/s] paper section 5, Table 1
initial: {x: 0, y: 300, psi: 0, r: 0}                  # [m, m, rad, rad/s] paper Table 1
path: {x0: 0, y0: 0, course: 0}                        # the x axis, paper Figure 1

disturbance:                 # case 3, paper eq. 66: eta(t) = 0.2 sin(0.1 t) + 0.3 sin(0.3 t) [rad/s^2]
  constant: 0
  sine:
    - {amplitude: 0.2, frequency: 0.1, phase: 0}
    - {amplitude: 0.3, frequency: 0.3, phase: 0}

controller:
  type: fdo-tlc                # the paper's proposed controller
  k: 0.005                     # [1/m] guidance gain, paper section 5
  zeta: 0.7                    # [-] PD-eigenvalue damping, paper section 5
  ndo: {gain: 1}               # [1/s] NDO-TLC's observer gain c, paper section 5
  fdo:
    beta: 1000                 # [-] learning rate, paper section 5
    lyapunov_weight: 1         # [-] Q = I, paper section 5
    membership_width: 1        # Gaussian memberships, paper eq. 63
    membership_spacing: 0.1
