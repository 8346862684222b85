study: bad-exclude-settled
scene: inclined_wall
grid:
  bond: [0.5, 1.0]
exclude: {require_settled: 1}
