base: b.yaml
set: {vessel.K: !!int 0.707}
grid: {vessel.T: [0.3]}
