scene: zero_gravity_droplet
,
