# Error against run time, resolution: the static contact angle at s_fs = 0.03, Bo = 0.5 for
# drops of R = 1.5 ... 3 h. Error relative to R = 3 h. end_time 1100: the drop settles (under
# gravity from physics version 6) at the latest settle.max_time (600) after the set-up, and the
# angle needs a stop.window after it (version 5's R = 3 h drop settled at t = 621, so end_time 700
# measured nothing).
study: convergence-contact-angle-resolution
scene: sessile_droplet
bond: 0.5
wall: {s_fs: 0.03}
stop: {end_time: 1100}
grid:
  droplet_radius_h: [1.5, 2, 2.5, 3]
convergence: {quantity: contact_angle_deg, axis: droplet_radius_h, finest: max}
