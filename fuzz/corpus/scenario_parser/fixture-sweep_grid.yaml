# A grid of 2 x 2 x 2 = 8 cases, expanded with the last key fastest; the cases with
# disturbance.constant 1e300 become non-finite (recorded, exit 1).
base: sweep_base.yaml
controllers: [tlc]
set:
  simulation.duration: 1
grid:
  vessel.K: [0.5, 0.7]
  controller.sold_start: [output, command]
  disturbance.constant: [0, 1e300]
