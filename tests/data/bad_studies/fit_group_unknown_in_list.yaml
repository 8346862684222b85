# fit.group_by lists a key the scene does not have: refused, naming the key.
study: bad-fit-group-list
scene: inclined_wall
grid:
  bond: [0.5, 1.0]
fit: {group_by: [case, wall.roughness]}
