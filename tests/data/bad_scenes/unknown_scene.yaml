droplet_radius_h: 6
scene: zero_gravity_droplett
