# T drawn around 0, so that some draws are negative: those cases are invalid (with the
# scenario rule as their reason), the others run; the exit code is 1.
base: sweep_base.yaml
controllers: [tlc, fdo-tlc]
set:
  simulation.duration: 5
monte_carlo:
  seed: 3
  cases: 8
  draws:
    vessel.T: {uniform: [-0.3, 0.5]}
