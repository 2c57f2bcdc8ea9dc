# A drawn key that the scenario does not have.
base: sweep_base.yaml
monte_carlo:
  seed: 1
  cases: 2
  draws:
    vessel.Kx: {uniform_relative: 0.3}
