# A yaw disturbance of 1e300 rad/s^2 overflows the state within the first RK4 step.
name: cli-non-finite
disturbance:
  constant: 1e300
simulation:
  duration: 10
