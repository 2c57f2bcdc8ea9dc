initial: {x: 0, y: 1e5, psi: 180, r: 0.5}
controller: {type: tlc, command_we: 90}
simulation: {duration: 1, step: 0.01}
