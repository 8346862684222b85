# Error against run time, resolution: the sliding drop's Ca / (Bo sin alpha) (terminal velocity
# from the exponential fit) at Bo = 1, alpha = 60 deg, s_fs = 0.03 for R = 1.5 ... 3 h.
study: convergence-sliding-resolution
scene: inclined_wall
bond: 1.0
inclination_deg: 60
wall: {s_fs: 0.03}
stop: {terminal_velocity_rel_tol: 0.02, end_time: 3000}
grid:
  droplet_radius_h: [1.5, 2, 2.5, 3]
convergence: {quantity: ca_over_bo_sin_alpha, axis: droplet_radius_h, finest: max}
