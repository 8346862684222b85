droplet_radius_h: 6
fluid:
  s_ff: 0.05
