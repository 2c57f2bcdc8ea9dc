# 40 Monte Carlo cases x 3 controllers of 20 s each (sweep_base.yaml): the multi-threaded
# sweep that `make test-tsan` runs under ThreadSanitizer with --jobs 2 and --jobs 4. Every
# draw is a valid scenario, so the sweep exits 0 and any other exit status is a failure.
base: sweep_base.yaml
controllers: [tlc, ndo-tlc, fdo-tlc]
monte_carlo:
  seed: 4
  cases: 40
  draws:
    vessel.K: {uniform_relative: 0.3}
    vessel.T: {uniform_relative: 0.3}
    disturbance.sine[0].amplitude: {uniform: [0.1, 0.3]}
    disturbance.sine[1].amplitude: {uniform: [0.1, 0.5]}
