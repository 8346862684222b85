# Issue 13: the lattice wall's contact-angle hysteresis, and an amorphous wall's (wall.jitter:
# every wall site displaced within +-jitter spacings per axis, a seeded hash). Caps started
# flatter (45 deg) and steeper (110 deg) than the static angle on the flat s_fs 0.03 wall, no
# gravity: each stops at its receding or advancing limit, and the gap between the two is the
# wall's hysteresis. The settle window is long (400, drift <= 0.005) so that a drop still creeping
# is not taken for a pinned one: at R = 2 h with the default window (100, 0.01) the lattice wall's
# pair settled at 72.7 and 81.0 deg (edge angles; t = 250), with this one at 74.8 and 78.7
# (t = 640 and 720; session 27). Same session, jitter 0.15: 68.5 and 80.1. At R = 2 and 3 h.
# 12 drops, each under a minute (R = 2 h) to a few minutes (3 h) on one core.
#   fracsph run studies/wall-jitter-hysteresis.yaml -j 2 && fracsph report campaigns/wall-jitter-hysteresis
study: wall-jitter-hysteresis
scene: inclined_wall
bond: 0.0
wall: {s_fs: 0.03}
initial: {shape: cap}
ramp: {s_fs_time: 0.0}
settle: {window: 400, max_time: 1500, tolerance: 0.005}
stop: {end_time: 2000, after_settle: true}
grid:
  wall.jitter: [0.0, 0.1, 0.2]
  droplet_radius_h: [2, 3]
  initial.contact_angle_deg: [45, 110]
