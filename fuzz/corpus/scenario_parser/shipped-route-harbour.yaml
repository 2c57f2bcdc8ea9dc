# A harbour approach: 800 m in along the fairway, then a sharp 150-degree turn into the
# basin, 300 m to the berth. Sharp corners, switched within 20 m of each waypoint's normal.
# The paper's vessel and tuning, the paper's case-3 disturbance (for a constant one:
# --set disturbance.constant=0.1 with disturbance.sine=[]).
# Format: docs/scenario-format.md; the route and its results: docs/routes.md.
name: route-harbour

vessel: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}   # [1/s, s, s^2, m/s] paper section 5
initial: {x: 0, y: -30, psi: 0, r: 0}                  # [m, m, rad, rad/s]

path:
  type: waypoints
  # [north, east] m: 800 m north, then back south-east at 150 degrees to the first leg.
  points: [[0, 0], [800, 0], [540.19, 150]]
  switch_radius: 20            # [m]

disturbance:                 # paper case 3, eq. 66
  constant: 0
  sine:
    - {amplitude: 0.2, frequency: 0.1, phase: 0}
    - {amplitude: 0.3, frequency: 0.3, phase: 0}

controller:
  type: fdo-tlc

simulation:
  duration: 300                # [s]
  step: 0.01                   # [s]
