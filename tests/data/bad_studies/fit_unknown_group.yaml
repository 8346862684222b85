study: bad-fit
scene: inclined_wall
grid:
  bond: [0.5, 1.0]
fit: {law: ca_vs_bo_sin_alpha, group_by: wall.sfs}
