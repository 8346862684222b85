study: bad-exclude
scene: inclined_wall
grid:
  bond: [0.5, 1.0]
exclude: {max_film_fraction: 3}
