# Error against run time, resolution: the static contact angle at s_fs = 0.03, Bo = 0.5 for
# drops of R = 1.5 ... 3 h. Error relative to R = 3 h.
study: convergence-contact-angle-resolution
scene: sessile_droplet
bond: 0.5
wall: {s_fs: 0.03}
stop: {end_time: 700}
grid:
  droplet_radius_h: [1.5, 2, 2.5, 3]
convergence: {quantity: contact_angle_deg, axis: droplet_radius_h, finest: max}
