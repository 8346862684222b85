study: bad-names
scene: zero_gravity_droplet
cases:
  - {name: a, droplet_radius_h: 2}
  - {name: a, droplet_radius_h: 3}
