# Quick demo, end to end (campaign -> fit -> report) in a few minutes on 2 cores:
#   fracsph run studies/quick-demo.yaml -j 2 && fracsph fit campaigns/quick-demo && fracsph report campaigns/quick-demo
# Six small drops (R = 1.5 h) sliding down a wall: 3 values of Bo sin(alpha) x 2 fluid-solid
# strengths, so the scaling law Ca = gamma Bo sin(alpha) - delta_theta (paper eq. 10) is fitted
# per s_fs. The viscosity is 10x the paper's so the terminal velocity is reached in a few hundred
# time units instead of ~3000 (tau ~ 1/friction). That changes the answer: this model's friction
# is not purely viscous, and Ca/(Bo sin alpha) came out 0.087 at s_fs = 0.02 here, against 0.036
# at mu = 0.03 (R = 2 h, s_fs = 0.03; tests/physics_long/test_wetting.cpp; physics version 2). A demo of the pipeline,
# not a result. The terminal velocity is wanted within 5% (the full studies ask 2%); at
# s_fs = 0.04 a 2% estimate needs more than 1000 time units.
study: quick-demo
scene: inclined_wall
droplet_radius_h: 1.5
fluid: {s_ff: 0.05, viscosity: 0.3}
stop: {terminal_velocity_rel_tol: 0.05, end_time: 1500}
grid:
  zip:
    bond: [0.5, 1.0, 1.5]
    inclination_deg: [30, 45, 60]
  wall.s_fs: [0.02, 0.04]
fit: {law: ca_vs_bo_sin_alpha, group_by: wall.s_fs}
