? [a, b]
: 1
? {c: d}
: 2
~: null
controller: ~
simulation: []
