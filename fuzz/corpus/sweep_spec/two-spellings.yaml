base: b.yaml
grid: {disturbance.sine[00].amplitude: [1], disturbance.sine[0].amplitude: [2]}
