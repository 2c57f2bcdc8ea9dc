# A station loop: a circle of radius 400 m about (0, 400) m, followed with the tangent angle
# increasing (direction ccw: turning to starboard). The vessel starts 20 m outside it.
# The paper's vessel and tuning, the paper's case-3 disturbance (for a constant one:
# --set disturbance.constant=0.1 with disturbance.sine=[]).
# Format: docs/scenario-format.md; the route and its results: docs/routes.md.
name: route-circle

vessel: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}   # [1/s, s, s^2, m/s] paper section 5
initial: {x: 0, y: -20, psi: 0, r: 0}                  # [m, m, rad, rad/s]

path:
  type: circle
  center: [0, 400]             # [north, east] m
  radius: 400                  # [m]
  direction: ccw

disturbance:                 # paper case 3, eq. 66
  constant: 0
  sine:
    - {amplitude: 0.2, frequency: 0.1, phase: 0}
    - {amplitude: 0.3, frequency: 0.3, phase: 0}

controller:
  type: fdo-tlc

simulation:
  duration: 600                # [s] about 1.2 laps
  step: 0.01                   # [s]
