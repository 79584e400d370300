name: bad
start: {x_m: 0}
primitives: [{type: box}]
