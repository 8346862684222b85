# The liquid's surface tension without curvature: a planar film 9 h thick in a periodic 4.71 h cell (box_h in whole spacings),
# two free surfaces, Kirkwood-Buff from the whole film's virial (docs/liquid-model.md, "Surface
# tension"). Physics version 7: sigma = 0.25048 +- 0.00008 (the calibration campaign's K = 0.0022
# job, 385 s; version 6: 0.10995, the core at rest, p_N -0.0002, p_T +0.0001); 7936 particles,
# about 6-8 min on one thread.
#   fracsph simulate studies/scenes/liquid-film.yaml
scene: liquid_slab
box_h: 4.8
film_h: 9.0
stop: {end_time: 300}
threads: 1
