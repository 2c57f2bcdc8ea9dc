# Base scenario of the sweep CLI tests: the paper's case 3 disturbance (eq. 66), 20 s only.
name: cli-sweep-base
disturbance:
  sine:
    - {amplitude: 0.2, frequency: 0.1, phase: 0}
    - {amplitude: 0.3, frequency: 0.3, phase: 0}
controller:
  type: fdo-tlc
  model: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}   # the nominal design model, held fixed
simulation:
  duration: 20
  step: 0.01
