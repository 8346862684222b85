study: bad-expect
scene: zero_gravity_droplet
cases:
  - {name: a, droplet_radius_h: 2, expect: {status: exploded}}
