study: bad-exclude-mach
scene: inclined_wall
grid:
  bond: [0.5, 1.0]
exclude: {max_terminal_mach: 1.5}
