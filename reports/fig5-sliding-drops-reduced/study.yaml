# Paper Fig. 5, reduced to fit one working session on 2 cores: 3 Bond numbers x 3 inclinations
# x 4 fluid-solid strengths = 36 sliding drops at the paper's viscosity (mu = 0.03), R = 2 h,
# the same scene settings as the full fig5-sliding-drops.yaml (405 jobs). Nine distinct values
# of Bo sin(alpha) from 0.14 to 1.5 per s_fs. The committed report reports/fig5-sliding-drops-reduced/
# comes from this study.
study: fig5-sliding-drops-reduced
scene: inclined_wall
droplet_radius_h: 2.0
fluid: {s_ff: 0.05, viscosity: 0.03}
wall: {velocity_model: extrapolated}
stop: {terminal_velocity_rel_tol: 0.02, end_time: 3000}
grid:
  bond: [0.28, 0.84, 1.50]
  inclination_deg: [30, 60, 90]
  wall.s_fs: [0.01, 0.02, 0.03, 0.04]
fit: {law: ca_vs_bo_sin_alpha, group_by: wall.s_fs}
