# Issue 13: wall-jitter-sliding (the same drops: Bo 1, alpha 60 deg, s_fs 0.03) at R = 5 h, on the
# lattice wall and on the amorphous wall of wall.jitter 0.2. There Ca/(Bo sin alpha) was 0.0121,
# 0.0113, 0.0111, 0.0111, 0.0101 at R = 1.5-4 h (level up to 3 h, -8.5% at 4 h) against the
# lattice's 0.0225 ... 0.0156 (reports/wall-jitter-sliding/): whether the amorphous wall's speed
# converges decides physics version 12's wall. A separate study, so the first one's campaign and
# report stand as they are. About 1000-1400 s of job time per drop (R = 4 h: 583-760 s).
#   fracsph run studies/wall-jitter-sliding-large.yaml -j 2 && fracsph report campaigns/wall-jitter-sliding-large
study: wall-jitter-sliding-large
scene: inclined_wall
bond: 1.0
inclination_deg: 60
wall: {s_fs: 0.03}
stop: {terminal_velocity_rel_tol: 0.02, end_time: 3000}
grid:
  wall.jitter: [0.0, 0.2]
  droplet_radius_h: [5]
