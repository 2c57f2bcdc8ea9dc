# The number of cases is not a whole number.
base: sweep_base.yaml
monte_carlo:
  seed: 1
  cases: twelve
  draws: {}
