scene: zero_gravity_droplet
threads: 2.5
