# Error against run time, time step: the sliding drop's Ca / (Bo sin alpha) at R = 2 h for
# C = 0.5 ... 0.125. Error relative to the smallest C.
study: convergence-sliding-cfl
scene: inclined_wall
droplet_radius_h: 2.0
bond: 1.0
inclination_deg: 60
wall: {s_fs: 0.03}
stop: {terminal_velocity_rel_tol: 0.02, end_time: 3000}
grid:
  cfl: [0.5, 0.25, 0.125]
convergence: {quantity: ca_over_bo_sin_alpha, axis: cfl, finest: min}
