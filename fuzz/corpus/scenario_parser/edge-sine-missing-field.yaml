disturbance:
  constant: 0.1
  sine:
    - {amplitude: 0.2, frequency: 0.1}
    - {amplitude: 0.3, phase: 0}
    - amplitude: .nan
      frequency: .inf
      phase: -.inf
simulation: {duration: 1, step: 0.01}
