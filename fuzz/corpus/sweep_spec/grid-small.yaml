base: b.yaml
grid:
  vessel.K: [0.5, 0.7]
