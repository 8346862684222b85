# Quick demo, end to end (campaign -> fit -> report) in a few minutes on 2 cores:
#   fracsph run studies/quick-demo.yaml -j 2 && fracsph fit campaigns/quick-demo && fracsph report campaigns/quick-demo
# Six small drops (R = 1.5 h) sliding down a wall: 3 values of Bo sin(alpha) x 2 fluid-solid
# strengths, so the scaling law Ca = gamma Bo sin(alpha) - delta_theta (paper eq. 10) is fitted
# per s_fs. The viscosity is 10x the paper's so the terminal velocity is reached in ~300 time
# units instead of ~3000 (tau ~ 1/friction); Ca/(Bo sin alpha) does not depend on mu in this
# linear-friction regime (physics.md, "Sliding drops").
study: quick-demo
scene: inclined_wall
droplet_radius_h: 1.5
fluid: {s_ff: 0.05, viscosity: 0.3}
stop: {terminal_velocity_rel_tol: 0.02, end_time: 1000}
grid:
  zip:
    bond: [0.5, 1.0, 1.5]
    inclination_deg: [30, 45, 60]
  wall.s_fs: [0.02, 0.04]
fit: {law: ca_vs_bo_sin_alpha, group_by: wall.s_fs}
