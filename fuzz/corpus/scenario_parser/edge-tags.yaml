name: !!binary aGVsbG8=
vessel: {K: !!float 0.707, T: !!str 0.332}
simulation: !custom {duration: 1}
