# The flow curve of plane Couette flow (couette_flow, flow-curve mode; docs/liquid-model.md):
# gap 3 h (H = 2.94), mu = 1, Adami walls moving at +-U/2, the wall speed in 11 levels of 100
# time units, up from U = 0.002944 (wall stress mu U/H = 1e-3) to U = 0.0883 (0.03) by factors
# of 1.97 and back down. A level settles as exp(-t 4 pi^2 nu / H^2), time constant 8.9: its
# average over the last 50 time units starts 5.6 time constants after the step.
# A Newtonian liquid gives wall_stress = mu shear_rate at every level, both ways
# (level_<l>_viscosity ~ 1, yield_stress_up ~ yield_stress_down ~ 0); a yield stress shows as
# levels that do not shear (shear_rate ~ 0 at a finite stress) and in the Bingham intercepts,
# static (on the way up) against dynamic (on the way down). Each candidate model is a case, so
# the side-by-side comparison is this one campaign; fluid.cohesion is given in each case, so the
# study means the same whatever the default model is.
#   fracsph run studies/liquid-model-couette.yaml -j 2
#   fracsph export campaigns/liquid-model-couette --what results --format md
# About 15 000 steps of 4 500 particles per case, 2-10 min each on one core of the shared 2-core
# machine (report: reports/liquid-model-couette/, physics version 8, 2252 s for 5 cases). From
# physics version 8 every case starts from the jittered lattice (couette_flow's initial.jitter 0.2).
study: liquid-model-couette
scene: couette_flow
threads: 1
gap_h: 3.0
fluid: {viscosity: 1.0, number_density: 39.2, eos: van_der_waals}  # physics versions 1-10: particle mass 1, the vdW EOS
wall: {velocity_model: extrapolated, layers: 5}
wall_speed: 0.0883
ramp: {levels: 6, min_speed: 0.002944, level_time: 100, window: 0.5}
stop: {end_time: 1100}
cases:
  - {name: plain-sph, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, wall.s_fs: 0.0}
  - {name: pairwise-spline, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.05, wall.s_fs: 0.05}
  - {name: long-range-v4, fluid.cohesion: long_range, fluid.far_attraction: 0.0011, fluid.far_repulsion: 0,
     wall.s_fs: 0.05}
  - {name: long-range-v6, fluid.cohesion: long_range, fluid.far_attraction: 0.00097, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1, wall.s_fs: 0.05}
  - {name: long-range, fluid.cohesion: long_range, fluid.far_attraction: 0.0022, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1, wall.s_fs: 0.05}
  # physics version 11's liquid: 20 particles per h^3 of mass 1.96, its K, 4 wall layers (1.1 h)
  - {name: long-range-v11, fluid.cohesion: long_range, fluid.eos: linear, fluid.number_density: 20.0, wall.layers: 4,
     fluid.far_attraction: 0.0079282, fluid.far_repulsion: 10, fluid.far_repulsion_wall_weight: 1, wall.s_fs: 0.05}
