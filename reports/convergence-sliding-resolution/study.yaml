# Error against run time, resolution: the sliding drop's Ca / (Bo sin alpha) (the measured front
# velocity, velocity_last) at Bo = 1, alpha = 60 deg, s_fs = 0.03 for R = 1.5 ... 4 h (the
# paper's mu = 0.03 and the extrapolated wall are the scene's defaults). R = 4 h is 19x the
# particles of R = 1.5 h: about an hour of one core on physics version 4.
study: convergence-sliding-resolution
scene: inclined_wall
bond: 1.0
inclination_deg: 60
wall: {s_fs: 0.03}
stop: {terminal_velocity_rel_tol: 0.02, end_time: 3000}
grid:
  droplet_radius_h: [1.5, 2, 2.5, 3, 4]
convergence: {quantity: ca_over_bo_sin_alpha, axis: droplet_radius_h, finest: max}
