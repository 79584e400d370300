image: m.pgm
resolution: 0
origin: [0, 0]
mode: odd
