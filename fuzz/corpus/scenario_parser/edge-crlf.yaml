name: crlf
simulation:
  duration: 1
  step: 0.01
