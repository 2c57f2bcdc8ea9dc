base: b.yaml
grid: {vessel.K: [1, 2], vessel.K: [3]}
