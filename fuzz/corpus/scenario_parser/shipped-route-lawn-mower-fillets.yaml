# The lawn-mower survey of route-lawn-mower.yaml with its corners rounded: each 90-degree
# corner is a 40 m arc tangent to both legs (path.turn_radius), a C1 path of lines and arcs.
# The paper's vessel and tuning, the paper's case-3 disturbance; for a constant one:
#   --set disturbance.constant=0.1 (and disturbance.sine=[] in the file).
# Compare the controllers: trackline run ... --set controller.type=tlc | ndo-tlc | fdo-tlc | los-pid.
# Format: docs/scenario-format.md; the route and its results: docs/routes.md.
name: route-lawn-mower-fillets

vessel: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}   # [1/s, s, s^2, m/s] paper section 5
initial: {x: 0, y: 40, psi: 0, r: 0}                   # [m, m, rad, rad/s] 40 m off the first leg

path:
  type: waypoints
  points: [[0, 0], [600, 0], [600, 150], [0, 150], [0, 300], [600, 300]]   # [north, east] m
  turn_radius: 40              # [m] every corner a 40 m arc tangent to both legs

disturbance:                 # paper case 3, eq. 66
  constant: 0
  sine:
    - {amplitude: 0.2, frequency: 0.1, phase: 0}
    - {amplitude: 0.3, frequency: 0.3, phase: 0}

controller:
  type: fdo-tlc

simulation:
  duration: 700                # [s] the route is about 2.6 km at 5 m/s
  step: 0.01                   # [s]
