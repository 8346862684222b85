# Paper Fig. 4 at the smallest of the shipped radii only (R = 1.77 h, the paper's smallest drop):
# the static contact angle against s_fs at Bo = 1, 7 jobs, a few minutes on 2 cores. The full
# fig4-contact-angles.yaml (3 radii, 21 jobs; its report is reports/fig4-contact-angles/) adds
# the resolution check.
study: fig4-contact-angles-small
scene: sessile_droplet
bond: 1.0
droplet_radius_h: 1.77
fluid: {s_ff: 0.05, viscosity: 0.03}
stop: {end_time: 900}
grid:
  wall.s_fs: [0.001, 0.005, 0.01, 0.02, 0.03, 0.04, 0.05]
