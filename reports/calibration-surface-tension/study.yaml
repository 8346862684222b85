# The liquid's surface tension against the strength K of its long-range attraction
# (fluid.far_attraction), on the planar film of liquid_slab (Kirkwood-Buff; docs/liquid-model.md,
# "Surface tension"): the calibration that fluid.surface_tension and the paper's sigma = 0.25 rest
# on. K = 0.0022 is the default from physics version 7 (0.00097 in versions 5-6). About 6-7 min
# of one core per job.
study: calibration-surface-tension
scene: liquid_slab
box_h: 4.8
film_h: 9.0
stop: {end_time: 300}
grid:
  fluid.far_attraction: [0.00097, 0.0016, 0.0022, 0.0028]
