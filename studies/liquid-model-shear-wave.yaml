# The liquid models side by side in the shear-wave test (docs/liquid-model.md): a decaying
# transverse wave in a periodic box (4.8 h) of relaxed, disordered liquid at mu = 1. A liquid
# decays at nu k^2 without a sign change (decay_rate_rel_error ~ 0, amplitude_sign_changes 0);
# a solid oscillates. The liquid of physics versions 3-4 (long_range without repulsion) is filled
# at its drop's interior density (40.13), where the SPH pressure balances the attraction's bulk
# pressure; its cases at the paper's viscosity (mu = 0.03, three decay times: 6-30 min each on one
# core) show what mu = 1 hides: it oscillates there, as plain SPH at the same background pressure
# does; the many-body repulsion fluid.far_repulsion (the default from physics version 5, with
# K = 0.0022 from version 7: case long-range) does not (docs/liquid-model.md). Every case names
# its model's keys, so the study means the same whatever the default is.
#   fracsph run studies/liquid-model-shear-wave.yaml -j 2
#   fracsph export campaigns/liquid-model-shear-wave --what results --format md
study: liquid-model-shear-wave
scene: shear_wave
threads: 1
fluid: {viscosity: 1.0, number_density: 39.2, eos: van_der_waals}  # physics versions 1-10: particle mass 1, the vdW EOS
amplitude: 0.01
stop: {end_time: 175}
cases:
  - {name: plain-sph, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0}
  - {name: plain-sph-p2, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.density: 40.9, fluid.number_density: 40.9}
  - {name: pairwise-spline, fluid.cohesion: pairwise_spline}
  - {name: pairwise-spline-small-amplitude, fluid.cohesion: pairwise_spline, amplitude: 0.001}
  - {name: vdw-pair, fluid.cohesion: vdw_pair}
  - {name: vdw-pair-repulsion-only, fluid.cohesion: vdw_pair, fluid.s_ff: 0.0}
  - {name: kernel-difference, fluid.cohesion: kernel_difference, fluid.cohesion_strength: 0.01}
  - {name: long-range-1h, fluid.cohesion: long_range, fluid.far_attraction: 0.005, fluid.far_range: 1.0,
     fluid.far_repulsion: 0}
  - {name: long-range-v4, fluid.cohesion: long_range, fluid.far_attraction: 0.0011, fluid.far_repulsion: 0,
     fluid.density: 40.13, fluid.number_density: 40.13}
  - {name: long-range-v4-small-amplitude, fluid.cohesion: long_range, fluid.far_attraction: 0.0011,
     fluid.far_repulsion: 0, fluid.density: 40.13, fluid.number_density: 40.13, amplitude: 0.001}
  - {name: long-range-v4-paper-viscosity, fluid.cohesion: long_range, fluid.far_attraction: 0.0011,
     fluid.far_repulsion: 0, fluid.density: 40.13, fluid.number_density: 40.13, fluid.viscosity: 0.03,
     stop.end_time: 2450}
  - {name: plain-sph-paper-viscosity, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.viscosity: 0.03,
     stop.end_time: 2450}
  - {name: plain-sph-pressure-0.8-paper-viscosity, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0,
     fluid.density: 40.13, fluid.number_density: 40.13, fluid.viscosity: 0.03, stop.end_time: 2450}
  - {name: far-repulsion-k0.0011, fluid.cohesion: long_range, fluid.far_attraction: 0.0011, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 0}
  - {name: long-range, fluid.cohesion: long_range, fluid.far_attraction: 0.0022, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1}
  - {name: far-repulsion-k0.0011-paper-viscosity, fluid.cohesion: long_range, fluid.far_attraction: 0.0011,
     fluid.far_repulsion: 10, fluid.far_repulsion_wall_weight: 0, fluid.viscosity: 0.03,
     stop.end_time: 2450}
  - {name: long-range-paper-viscosity, fluid.cohesion: long_range, fluid.far_attraction: 0.0022,
     fluid.far_repulsion: 10, fluid.far_repulsion_wall_weight: 1, fluid.viscosity: 0.03, stop.end_time: 2450}
  # physics version 11's liquid: 20 particles per h^3 of mass 1.96 and its K
  - {name: long-range-v11, fluid.cohesion: long_range, fluid.eos: linear, fluid.number_density: 20.0, fluid.far_attraction: 0.0079282,
     fluid.far_repulsion: 10, fluid.far_repulsion_wall_weight: 1}
  - {name: long-range-v11-paper-viscosity, fluid.cohesion: long_range, fluid.eos: linear, fluid.number_density: 20.0,
     fluid.far_attraction: 0.0079282, fluid.far_repulsion: 10, fluid.far_repulsion_wall_weight: 1,
     fluid.viscosity: 0.03, stop.end_time: 2450}
