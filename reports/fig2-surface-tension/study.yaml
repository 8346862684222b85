# Paper Fig. 2: surface tension sigma from Young-Laplace for drop radii R = 2..5 h
# (sigma should not depend on R). Hours on 2 cores at the default end time.
study: fig2-surface-tension
scene: zero_gravity_droplet
fluid: {s_ff: 0.05}
stop: {end_time: 400}
grid:
  droplet_radius_h: {from: 2, to: 5, step: 0.5}
