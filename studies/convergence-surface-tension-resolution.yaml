# Error against run time, resolution: sigma from Young-Laplace for drops of R = 2 ... 5 h
# (particle count grows as R^3). Error relative to R = 5 h; Richardson from the three finest.
#   fracsph run studies/convergence-surface-tension-resolution.yaml && fracsph report campaigns/convergence-surface-tension-resolution
study: convergence-surface-tension-resolution
scene: zero_gravity_droplet
fluid: {s_ff: 0.05}
stop: {end_time: 400}
grid:
  droplet_radius_h: [2, 2.5, 3, 3.5, 4, 5]
convergence: {quantity: surface_tension, axis: droplet_radius_h, finest: max}
