scene: zero_gravity_droplet
droplet_radius_h: 6
fluid:
  s_ff: 0.05
  viscosty: 0.001
