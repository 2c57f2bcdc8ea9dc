a: &a [*a]
b: &b {x: *b}
