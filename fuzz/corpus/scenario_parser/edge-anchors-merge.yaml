vessel: &v {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}
controller:
  type: ndo-tlc
  model:
    <<: *v
    K: 0.7
simulation: {duration: 2, step: 0.01}
