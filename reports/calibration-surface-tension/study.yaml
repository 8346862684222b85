# The liquid's surface tension against the strength K of its long-range attraction
# (fluid.far_attraction), on the planar film of liquid_slab (Kirkwood-Buff; docs/liquid-model.md,
# "Surface tension"): the calibration that fluid.surface_tension and the paper's sigma = 0.25 rest
# on. Physics version 11 (20 particles per h^3 of mass 1.96, the linear EOS): K = 0.0079282 is the
# default (film sigma 0.2482, session 24); the grid brackets it. Versions 7-10 (39.2 per h^3 of
# mass 1, the vdW EOS): K = 0.0022 for 0.2505, grid 0.00097-0.0028 (reports/ of version 7). About
# 2-4 min of one core per job on version 11.
study: calibration-surface-tension
scene: liquid_slab
box_h: 4.8
film_h: 9.0
stop: {end_time: 300}
grid:
  fluid.far_attraction: [0.0060, 0.0070, 0.0079282, 0.0090]
