base: b.yaml
set:
  disturbance.sine: [{amplitude: 0.1, frequency: 0.2, phase: 0}]
  controller: {k: 0.01}
grid:
  controller.zeta: [0.5, 0.9]
