# The practitioner's loop (issue 10): the Mariner-class cargo ship (docs/vessels.md M51)
# follows a coastal route with fillets in a current, waves and noisy sensors, every
# controller designed on the Nomoto model `trackline identify` fitted to the ship's 10/10
# zig-zag, running as a digital controller at 10 Hz.
#
#   trackline identify scenarios/ship-mariner-sea.yaml --out out/mariner-id    # the design model
#   trackline compare  scenarios/ship-mariner-sea.yaml --out out/mariner-sea  # every controller
#   trackline sweep    scenarios/sweep-mariner-current.yaml --out out/mariner-current
#
# The measured tables and what they show: docs/vessels.md, "The practitioner's loop".
# Format: docs/scenario-format.md.
name: ship-mariner-sea

vessel:
  type: mariner                 # L = 160.93 m, 7.7175 m/s, rudder servo 40 deg, 5 deg/s
initial: {x: 0, y: -200, psi: 0, r: 0}   # [m, m, rad, rad/s] 200 m west of the first leg

path:
  type: waypoints
  # [north, east] m: 3 km north, 45 degrees to starboard for 2.8 km, then east 3 km.
  points: [[0, 0], [3000, 0], [5000, 2000], [5000, 5000]]
  turn_radius: 800              # [m] fillets: wider than the ship's 35-degree turning radius (556 m)

environment:
  # 0.5 m/s towards east, across the first leg; slow Gauss-Markov variations (model.md M41-M43).
  current: {speed: 0.5, direction: 1.5708, speed_sigma: 0.05, direction_sigma: 0.1, time_constant: 600, seed: 1}
  # H_s = 2 m at the PM peak frequency (0.89 rad/s). yaw_gain: a wave yaw of RMS 3.8e-4 rad/s^2,
  # a quarter of the rudder's authority K/T delta_max = 1.4e-3 rad/s^2; heading_gain: a
  # wave-frequency heading of RMS 0.54 deg in the compass (the wave-filter problem).
  waves: {significant_height: 2, yaw_gain: 0.002, heading_gain: 0.05, seed: 2}

sensors:
  # A satellite receiver's 1 m, a gyrocompass's 0.2 deg, a rate gyro's 0.03 deg/s (one sigma).
  noise: {position: 1, heading: 0.0035, yaw_rate: 0.0005, seed: 3}

controller:
  gains: given                  # the hand-picked gains below as written (docs/tuning.md has the derived ones)
  type: fdo-tlc
  # `trackline identify` on this scenario (zigzag-10, every step): K = 0.05532 1/s,
  # T = 28.38 s, alpha fitted < 0 and clipped to 0; the speed is the ship's nominal one.
  model: {K: 0.05532, T: 28.38, alpha: 0, speed: 7.7175}
  omega_n: 0.1                  # [rad/s] the PD poles slowed to the ship's time scale
  k: 0.003                      # [1/m] guidance gain: a path pole k U = 0.023 1/s
  sample_time: 0.1              # [s] 10 Hz digital control, zero-order hold
  ndo: {gain: 0.2}              # [1/s] slower than the paper's: the sensor noise (docs/vessels.md)
  # The FDO's adaptive loop must be stable at the 0.1 s period (model.md section 5.1): beta 2
  # gives |lambda| T_s = 2.7 <= 2.83; epsilon chosen by a coarse search on this scenario.
  fdo: {beta: 2, epsilon: 0.05}
  los: {lookahead: 322}         # [m] two ship lengths (Fossen 2021: 1.5-2.5 L)

simulation:
  duration: 1800                # [s] the route takes about 1 150 s
  step: 0.05                    # [s] two plant steps per control sample

output:
  interval: 1                   # [s]
