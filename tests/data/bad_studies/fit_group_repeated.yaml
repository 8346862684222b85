# fit.group_by lists one key twice: refused, naming the key.
study: bad-fit-group
scene: inclined_wall
grid:
  bond: [0.5, 1.0]
fit: {group_by: [wall.s_fs, wall.s_fs]}
