# Error against run time, time step: sigma at R = 3 h for time-step factors C = 0.5 ... 0.0625
# (physics.md "Time step"; the default is 0.25). Error relative to the smallest C.
study: convergence-surface-tension-cfl
scene: zero_gravity_droplet
droplet_radius_h: 3.0
fluid: {s_ff: 0.05}
stop: {end_time: 400}
grid:
  cfl: [0.5, 0.25, 0.125, 0.0625]
convergence: {quantity: surface_tension, axis: cfl, finest: min}
