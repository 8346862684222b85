scene: zero_gravity_droplet
droplet_radius_h: 1e9
