scene: zero_gravity_droplet
droplet_radius_h: 1e9
threads: many
fluid:
  viscosity: 0
stop:
  end_tme: 3
