base: b.yaml
controllers: [tlc, ndo-tlc]
monte_carlo:
  seed: 1
  cases: 3
  draws:
    vessel.T: {uniform: [0.2, 0.4]}
    disturbance.sine[1].amplitude: {normal_relative: 0.1}
