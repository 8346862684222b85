scene: zero_gravity_droplet
threads: 2
droplet_radius_h: 6
threads: 4
