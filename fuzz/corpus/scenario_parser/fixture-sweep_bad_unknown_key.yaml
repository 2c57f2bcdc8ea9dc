# A misspelt top-level key.
base: sweep_base.yaml
controlers: [tlc]
grid: {vessel.K: [0.7]}
