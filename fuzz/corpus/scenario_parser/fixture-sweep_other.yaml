# sweep_mc.yaml with another seed: a different sweep, whose shards must not merge with its.
base: sweep_base.yaml
controllers: [tlc, ndo-tlc, fdo-tlc]
monte_carlo:
  seed: 8
  cases: 12
  draws:
    vessel.K: {uniform_relative: 0.3}
    vessel.T: {normal: {mean: 0.332, std: 0.03}}
    disturbance.sine[1].amplitude: {uniform: [0.1, 0.5]}
