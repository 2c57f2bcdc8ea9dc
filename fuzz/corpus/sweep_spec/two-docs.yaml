base: b.yaml
grid: {vessel.K: [1]}
---
base: c.yaml
