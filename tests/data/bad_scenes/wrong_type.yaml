scene: zero_gravity_droplet
# the radius is in smoothing lengths
droplet_radius_h: big
