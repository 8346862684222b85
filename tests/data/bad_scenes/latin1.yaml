scene: zero_gravity_droplet
note: café au lait
