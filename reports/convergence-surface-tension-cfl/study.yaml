# Error against run time, time step: the liquid's own sigma (a planar film, liquid_slab,
# Kirkwood-Buff: the calibration's measure, docs/liquid-model.md "Surface tension") for
# time-step factors C = 0.5 ... 0.0625 (physics.md "Time step"; the default is 0.25). Error
# relative to the smallest C. Until physics version 7 this study converged eq. (6)-(7)'s
# estimator on a zero-gravity drop of R = 3 h, which is not this liquid's sigma (0.48 there on
# version 7 against the film's 0.25) and has no core at that radius.
# The film's sigma has a window standard error of ~0.00008 (0.03%; surface_tension_stderr):
# differences between time steps below that are noise, not a time-step error.
#   fracsph run studies/convergence-surface-tension-cfl.yaml -j 2 && fracsph report campaigns/convergence-surface-tension-cfl
study: convergence-surface-tension-cfl
scene: liquid_slab
box_h: 4.8
film_h: 9.0
stop: {end_time: 300}
grid:
  cfl: [0.5, 0.25, 0.125, 0.0625]
convergence: {quantity: surface_tension, axis: cfl, finest: min}
