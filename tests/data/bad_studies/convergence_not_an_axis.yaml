study: bad-convergence
scene: zero_gravity_droplet
grid:
  droplet_radius_h: [2, 3]
convergence: {quantity: surface_tension, axis: cfl}
