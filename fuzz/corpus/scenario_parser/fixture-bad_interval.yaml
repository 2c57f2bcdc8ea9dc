# 0.015 s is not a whole number of 0.01 s steps.
output:
  interval: 0.015
