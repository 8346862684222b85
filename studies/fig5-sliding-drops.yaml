# Paper Fig. 5: sliding drops, 9 Bond numbers x 9 inclinations x 5 fluid-solid strengths = 405
# jobs. Bo is reached through g at R = 2 h (physics.md, "Cost"), the wall is periodic along the
# slope, and every run stops once its terminal velocity (exponential fit) is known to 2%.
# Physics version 7, estimated from the reduced study's 36 drops (README "Performance"; mean
# 346 s of job time a drop beside CI runs): ~19.5 h on 2 cores with its 5 shared set-ups, ~55 min
# on 64 Slurm cores; resume across sessions, or run it on Slurm. (Version 3's estimate was ~7 h:
# its drops were shorter and did not settle; version 4 settles them damped, settle.damping.)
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
