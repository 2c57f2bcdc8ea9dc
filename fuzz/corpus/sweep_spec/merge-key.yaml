base: b.yaml
set: &a {vessel.K: 0.7}
grid: {<<: *a}
