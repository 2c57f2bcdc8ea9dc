# The long-run CLI test (tests/cli/support/long_run.cmake): TLC in the paper's case 3
# (eq. 66 disturbance, 300 m off the line) at h = 1e-3 s. The test sets simulation.duration
# (1e4 s = 10^7 steps, and a tenth of it) and output.interval (10^4 rows either way).
name: long-run
vessel: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}
controller:
  type: tlc
  model: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}
disturbance:
  sine:
    - {amplitude: 0.2, frequency: 0.1, phase: 0}
    - {amplitude: 0.3, frequency: 0.3, phase: 0}
simulation:
  duration: 10000
  step: 0.001
output:
  interval: 1
