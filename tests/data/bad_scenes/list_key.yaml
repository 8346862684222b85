scene: zero_gravity_droplet
? [a, b]
: 1
