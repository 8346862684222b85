study: bad-case
scene: zero_gravity_droplet
cases:
  - {name: a, droplet_radius_h: 2}
  - {name: b, fluid.viscosityy: 10}
