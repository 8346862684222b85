# The liquid models in the Poiseuille channel (docs/liquid-model.md): gap 4 h, period 4.8 h,
# mu = 1, Adami walls, body forces 1e-4 and 1.6e-3 (the issue's acceptance points). The pair
# force of eq. (3) does not flow at 1e-4; the default of physics version 3 (long_range, walls of
# weight s_fs/s_ff = 1) comes within 5% of the parabola at both (WallFlows tests).
#   fracsph run studies/liquid-model-poiseuille.yaml -j 2
#   fracsph export campaigns/liquid-model-poiseuille --what results --format md
study: liquid-model-poiseuille
scene: poiseuille_channel
threads: 1
wall: {velocity_model: extrapolated}
stop: {end_time: 300}
grid:
  body_force: [1.0e-4, 1.6e-3]
cases:
  - {name: plain-sph, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, wall.s_fs: 0.0}
  - {name: pairwise-spline, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.05, wall.s_fs: 0.05}
  - {name: long-range, fluid.cohesion: long_range, wall.s_fs: 0.05}
