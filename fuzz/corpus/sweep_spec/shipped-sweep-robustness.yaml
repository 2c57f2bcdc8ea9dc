# Robustness of TLC, NDO-TLC and FDO-TLC: 1,000 Monte Carlo cases of the paper's case 3
# (Qiu et al. 2018, eq. 66: eta = 0.2 sin(0.1 t) + 0.3 sin(0.3 t), 520 s from 300 m off the
# line), each run with all three controllers. In every case the vessel's K and T and both
# disturbance amplitudes are drawn independently and uniformly within +-30 % of their
# nominal values (K in [0.4949, 0.9191] 1/s, T in [0.2324, 0.4316] s, the amplitudes in
# [0.14, 0.26] and [0.21, 0.39] rad/s^2).
#
# The controllers keep the nominal design model (`set` below): the drawn K and T are model
# error that the controller does not know. Without it the base's omitted controller.model
# would follow every drawn vessel, and each controller would be designed on the true plant.
#
# Run:    trackline sweep scenarios/sweep-robustness.yaml --out out/robustness
# Shards: trackline sweep scenarios/sweep-robustness.yaml --shard K/N --out out/robustness-K
#         (K = 0..N-1), then trackline merge out/robustness-* --out out/robustness
# Format and outputs: docs/sweep.md.
base: paper-case3.yaml
controllers: [tlc, ndo-tlc, fdo-tlc]
set:
  controller.model: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}   # the paper's nominal vessel
monte_carlo:
  seed: 20180601
  cases: 1000
  draws:
    vessel.K: {uniform_relative: 0.3}
    vessel.T: {uniform_relative: 0.3}
    disturbance.sine[0].amplitude: {uniform_relative: 0.3}
    disturbance.sine[1].amplitude: {uniform_relative: 0.3}
