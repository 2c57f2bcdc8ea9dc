# trackline scenario with every key at its default, controller fdo-tlc.
# The defaults are the paper's case 1 (Qiu et al. 2018, section 5 and Table 1: the LanXin USV,
# 300 m off the track line, no disturbance) with the readings that reproduce Table 2 where
# the paper prints no value or a value that does not reproduce it (docs/reproduction.md).
# Every key is optional: delete a key to keep its default, or change it here or with
# --set key.path=value. Angles are in rad. Format: docs/scenario-format.md.
# Comments: [unit] meaning (source of the default value).

name: "scenario"                    # free text, used in reports

vessel:                             # the true vessel, r' = -(r + alpha r^3)/T + K/T delta + eta
  K: 0.707                          # [1/s] rudder gain K (paper section 5)
  T: 0.332                          # [s] yaw time constant T (paper section 5)
  alpha: 0.001                      # [s^2] cubic (Norrbin) coefficient alpha (paper section 5)
  speed: 5                          # [m/s] resultant speed U_n (paper Table 1)

initial:                            # initial state
  x: 0                              # [m] along-track (north) position (paper Table 1)
  y: 300                            # [m] across-track (east) position (paper Table 1)
  psi: 0                            # [rad] heading psi (paper Table 1)
  r: 0                              # [rad/s] yaw rate r (paper Table 1)

disturbance:                        # yaw-channel uncertainty eta(t) = c + sum A sin(omega t + phi) [rad/s^2] (model.md M4)
  constant: 0                       # [rad/s^2] constant part c (paper case 1: no disturbance)
  sine: []                          # [list] components A sin(omega t + phi); [] for none (paper case 1; cases 2, 3 are paper eq. 65, 66)

path:                               # the straight track line
  x0: 0                             # [m] a point of the line, north (paper Figure 1: the x axis)
  y0: 0                             # [m] a point of the line, east (paper Figure 1: the x axis)
  course: 0                         # [rad] course chi of the line (paper Figure 1: the x axis)

rudder:                             # steering machine limits (model.md M20)
  max_angle: .inf                   # [rad] bound on |delta|; .inf = no limit (no limit, as in the paper)
  max_rate: .inf                    # [rad/s] bound on |delta'|; .inf = no limit (no limit, as in the paper)

controller:                         # path-following controller
  type: fdo-tlc                     # [tlc | ndo-tlc | fdo-tlc] the controller (the paper's proposed controller)
  k: 0.005                          # [1/m] guidance gain k of w_e = psi + atan(k y), model.md M5 (paper section 5)
  zeta: 0.7                         # [-] damping zeta of the PD-eigenvalues (paper section 5)
  omega_n: 3                        # [rad/s] natural frequency omega_n of the PD-eigenvalues (paper section 5; for ndo-tlc calibrated to Table 2, the paper prints 2; see docs/reproduction.md)
  sold_time_constant: 2.3885        # [s] SOLD time constant T_s, model.md M9 (calibrated to Table 2, see docs/reproduction.md)
  sold_start: output                # [output | command] SOLD initial state: s1(0) = w_e(0) or w_e*, s2(0) = 0 (the reading that gives Table 2 case 1, see docs/reproduction.md)
  command_we: 0                     # [rad] command w_e*; 0 is path following (paper section 3.2)
  # model:                          # omitted, so equal to the vessel; uncomment to fix the design model
  #   K: 0.707                      # [1/s] rudder gain K (paper section 5)
  #   T: 0.332                      # [s] yaw time constant T (paper section 5)
  #   alpha: 0.001                  # [s^2] cubic (Norrbin) coefficient alpha (paper section 5)
  #   speed: 5                      # [m/s] resultant speed U_n (paper Table 1)
  ndo:                              # nonlinear disturbance observer (ndo-tlc)
    gain: 1                         # [1/s] observer gain c of p(r) = c (r + r^3/3), model.md M16 (paper section 5)
  fdo:                              # fuzzy disturbance observer (fdo-tlc)
    epsilon: 1.6                    # [1/s] observer gain epsilon, paper eq. 40 (calibrated to Table 2, the paper prints 4; see docs/reproduction.md)
    beta: 1000                      # [-] learning rate beta of the adaptive law, paper eq. 54 (paper section 5)
    theta_bound: 10                 # [rad/s^2] projection radius M_theta on ||theta|| (not in the paper; never acts in the paper's cases)
    lyapunov_weight: 1              # [-] q of Q = q I for P, model.md M19 (paper section 5: Q = I)
    membership_width: 1             # [rad, rad/s] Gaussian membership width (paper eq. 63)
    membership_spacing: 0.1         # [rad, rad/s] distance between membership centres (paper eq. 63)

simulation:                         # fixed-step RK4 simulation (model.md M21)
  duration: 520                     # [s] simulated time T_f (calibrated to Table 2, see docs/reproduction.md)
  step: 0.01                        # [s] RK4 step h (library default; 0.001 s changes no printed digit)
  converged_cross_track: 1          # [m] convergence band on max |y| over the last 10 % of the run (library default, not in the paper)

output:                             # trajectory output
  interval: 0.1                     # [s] time between trajectory rows; 0 = every step (library default, not in the paper)
