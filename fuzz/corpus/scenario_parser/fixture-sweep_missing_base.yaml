# The base scenario does not exist.
base: no_such_base.yaml
grid: {}
