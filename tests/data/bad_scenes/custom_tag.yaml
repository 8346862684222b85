scene: zero_gravity_droplet
droplet_radius_h: !metres 6
