# The stiff-extreme study's fully wetting case as a single scene: a wall that attracts the liquid
# 1.74 times as strongly as the liquid itself (w = 1.74: s_fs = 0.18 under physics version 10's
# map; s_fs = 0.1 gave it on versions 5-9, and gives w = 1.14 on version 10).
scene: inclined_wall
droplet_radius_h: 1.5
bond: 1.0
inclination_deg: 45
fluid: {s_ff: 0.05, viscosity: 0.03}
wall: {s_fs: 0.18}
relax: {time: 60}
ramp: {s_fs_time: 40, gravity_time: 40}
stop: {end_time: 300, terminal_velocity_rel_tol: 0.02}
