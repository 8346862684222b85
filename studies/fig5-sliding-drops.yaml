# Paper Fig. 5: sliding drops, 9 Bond numbers x 9 inclinations x 5 fluid-solid strengths = 405
# jobs. Bo is reached through g at R = 2 h (physics.md, "Cost"), the wall is periodic along the
# slope, and every run stops once its terminal velocity (exponential fit) is known to 2%.
# Physics version 3, estimated from two of its drops (README "Performance"): ~7 h on 2 cores with
# its 5 shared set-ups, ~16-17 min on 64 Slurm cores; resume across sessions, or run it on Slurm.
# Its drops did not settle within settle.max_time on version 3 (settled = 0, excluded by
# require_settled); version 4 settles them damped (settle.damping).
# studies/fig5-sliding-drops-reduced.yaml is its 36-job subset.
study: fig5-sliding-drops
scene: inclined_wall
droplet_radius_h: 2.0
fluid: {s_ff: 0.05, viscosity: 0.03}
wall: {velocity_model: extrapolated}
stop: {terminal_velocity_rel_tol: 0.02, end_time: 3000}
grid:
  bond: [0.14, 0.28, 0.42, 0.56, 0.70, 0.84, 0.98, 1.22, 1.50]
  inclination_deg: {from: 10, to: 90, count: 9}
  wall.s_fs: [0.01, 0.02, 0.03, 0.04, 0.05]
fit: {law: ca_vs_bo_sin_alpha, group_by: wall.s_fs}
