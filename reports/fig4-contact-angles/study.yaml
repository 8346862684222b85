# Paper Fig. 4: static contact angle against the fluid-solid strength s_fs, Bo = 1, for several
# drop radii (resolution independence). physics.md bands: 10-40 deg at 0.05, 50-90 at 0.03,
# 105-145 at 0.01, > 120 at 0.001. 21 jobs; the R = 3.5 h ones dominate. end_time 1300 covers the
# longest settling (set-up 150 + settle.max_time 600) and two stop.windows after it (physics
# version 6: the drops settle damped under gravity, then are measured undamped). The committed
# report is reports/fig4-contact-angles/.
study: fig4-contact-angles
scene: sessile_droplet
bond: 1.0
fluid: {s_ff: 0.05, viscosity: 0.03}
stop: {end_time: 1300}
grid:
  droplet_radius_h: [1.77, 2.5, 3.5]
  wall.s_fs: [0.001, 0.005, 0.01, 0.02, 0.03, 0.04, 0.05]
