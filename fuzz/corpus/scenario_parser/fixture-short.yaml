# A short valid run for the CLI tests: the paper's case 2 (eta = 0.2 sin(0.1 t)) for 60 s.
name: cli-short
disturbance:
  sine:
    - {amplitude: 0.2, frequency: 0.1, phase: 0}
controller:
  type: fdo-tlc
simulation:
  duration: 60
  step: 0.01
output:
  interval: 0.5
