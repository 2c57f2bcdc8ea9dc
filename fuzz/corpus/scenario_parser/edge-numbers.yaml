vessel: {K: 0x10, T: 0o7, alpha: 1_000, speed: +.5e1}
initial: {x: -0.0, y: 1e308, psi: 4.9e-324, r: -1.7976931348623157e308}
simulation: {duration: 1e12, step: 1e-300, converged_cross_track: 1e-320}
output: {interval: 0}
