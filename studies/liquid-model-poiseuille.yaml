# The liquid models in the Poiseuille channel (docs/liquid-model.md): gap 4 h, period 4.8 h,
# mu = 1, Adami walls, body forces 1e-4 and 1.6e-3 (the issue's acceptance points). The pair
# force of eq. (3) does not flow at 1e-4; the liquid of physics versions 3-4 (long_range without
# repulsion, walls of weight w(s_fs): 0.87 at 0.05 to version 9, 0.77 from version 10) comes within 5% of the parabola at both, and so must the
# default of version 7 (case long-range, K = 0.0022; versions 5-6: 0.00097; WallFlows tests).
# Every case names its model's keys.
#   fracsph run studies/liquid-model-poiseuille.yaml -j 2
#   fracsph export campaigns/liquid-model-poiseuille --what results --format md
study: liquid-model-poiseuille
scene: poiseuille_channel
threads: 1
fluid: {number_density: 39.2, eos: van_der_waals}  # physics versions 1-10: particle mass 1, the vdW EOS
wall: {velocity_model: extrapolated, layers: 5}
stop: {end_time: 300}
grid:
  body_force: [1.0e-4, 1.6e-3]
cases:
  - {name: plain-sph, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, wall.s_fs: 0.0}
  - {name: pairwise-spline, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.05, wall.s_fs: 0.05}
  - {name: long-range-v4, fluid.cohesion: long_range, fluid.far_attraction: 0.0011, fluid.far_repulsion: 0,
     wall.s_fs: 0.05}
  - {name: long-range, fluid.cohesion: long_range, fluid.far_attraction: 0.0022, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1, wall.s_fs: 0.05}
