scene: zero_gravity_droplet
threads:
droplet_radius_h: 6
