# Error against run time, resolution: sigma from Young-Laplace for drops of R = 2 ... 5 h
# (particle count grows as R^3). Error relative to R = 5 h; Richardson from the three finest.
# This is eq. (6)-(7)'s estimator, the paper's Fig. 2 measure, which is not the liquid's sigma
# from physics version 7 on (0.48-0.60 against the planar film's 0.25: docs/liquid-model.md,
# "Physics version 7"); its resolution error is still what a user of Fig. 2 needs. The liquid's
# sigma itself is surface_tension_core (R >= 4 h) or the planar film's (liquid_slab).
#   fracsph run studies/convergence-surface-tension-resolution.yaml && fracsph report campaigns/convergence-surface-tension-resolution
study: convergence-surface-tension-resolution
scene: zero_gravity_droplet
fluid: {s_ff: 0.05}
stop: {end_time: 400}
grid:
  droplet_radius_h: [2, 2.5, 3, 3.5, 4, 5]
convergence: {quantity: surface_tension, axis: droplet_radius_h, finest: max}
