# Does the sliding speed follow continuum theory's dependence on viscosity? The drop of
# studies/convergence-sliding-resolution.yaml at R = 2 h (Bo = 1, alpha = 60 deg, s_fs = 0.03) at
# mu = 0.03 (the paper's), 0.1, 0.3 and 1. In creeping flow Ca / (Bo sin alpha) does not depend
# on mu (its drag is linear in mu v); docs/sliding-speed-estimate.md estimates 0.07-0.12 there
# for this 75-79 deg drop, and about 0.02 at mu = 0.03, where the drop runs at Re ~ 500 (base
# radius) and a wall
# boundary layer carries most of the drag. Our drops at mu = 0.03 measure 0.0208; a value at
# mu = 1 well below the creeping-flow estimate is a friction of the particle model's own.
# Each viscosity settles its own drop. 1928 s of job time on physics version 10. One drop per
# mu, so the fit section has no line; K for every drop: `--what results` (ca_over_bo_sin_alpha).
#   fracsph run studies/sliding-viscosity.yaml -j 2
#   fracsph export campaigns/sliding-viscosity --what velocities --format md
study: sliding-viscosity
scene: inclined_wall
droplet_radius_h: 2.0
bond: 1.0
inclination_deg: 60
wall: {s_fs: 0.03}
# No Mach stop: at mu = 0.03 this drop passes 0.1 c (v_last 0.15 c on version 7), and its value is
# the reference.
stop: {terminal_velocity_rel_tol: 0.02, end_time: 3000}
grid:
  fluid.viscosity: [0.03, 0.1, 0.3, 1.0]
fit: {law: ca_vs_bo_sin_alpha, group_by: fluid.viscosity}
