initial: {x: 0, y: 1e5, psi: 3.141592653589793, r: 1}
disturbance: {constant: 1}
rudder: {max_angle: 0.6109, max_rate: 0.0873}
controller: {type: fdo-tlc, fdo: {theta_bound: 0.5}}
simulation: {duration: 2, step: 0.01}
