# The shear wave's excess decay against the packing's number density at fixed h (issue 13;
# docs/liquid-model.md, "The shear wave's excess decay shrinks as the neighbour
# number falls"). At the
# paper's viscosity the model liquid of physics version 10 (number density 39.2 per h^3, 164
# neighbours in the quintic kernel's support) decays 17% faster than nu k^2, and so does plain SPH
# without cohesion: a discretisation error, not the cohesion. Here plain SPH (no cohesion, the
# linear EOS cut at rho0 = fluid.density, c0 = 1 ~ the van der Waals liquid's 0.97 at 39.2) and the
# long_range liquid (its attraction K scaled with 1/n^2 to keep the mean-field cohesion, and so
# sigma, at 0.0022 x (39.2/n)^2) run at one kinematic viscosity per group (mu scaled with the
# density): nu = 0.1/39.2 (three decay times by t = 786) and the paper's nu = 0.03/39.2 (2450),
# and the liquid at n = 20 also at mu = 1's nu = 1/39.2 (175, the CI test's),
# so every case has the same Reynolds number and decay time, and only the packing changes (but
# for box_h 4.8 rounded to whole spacings: 4.71-4.89 h).
# n = 49 is out of reach (the jittered start exceeds the EOS's valid density at step 1).
# 4443 s of job time on one core (session 23, beside a campaign and a CI run).
#   fracsph run studies/liquid-model-shear-wave-packing.yaml -j 2
#   fracsph export campaigns/liquid-model-shear-wave-packing --what results --format md
study: liquid-model-shear-wave-packing
scene: shear_wave
threads: 1
amplitude: 0.01
stop: {end_time: 786}
cases:
  # plain SPH, nu = 0.1/39.2
  - {name: plain-vdw-n39.2, fluid.number_density: 39.2, fluid.eos: van_der_waals, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.viscosity: 0.1}
  - {name: plain-n15, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 15.0, fluid.number_density: 15.0,
     fluid.viscosity: 0.03826530612244898}
  - {name: plain-n20, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 20.0, fluid.number_density: 20.0,
     fluid.viscosity: 0.05102040816326531}
  - {name: plain-n20-seed2, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 20.0, fluid.number_density: 20.0,
     fluid.viscosity: 0.05102040816326531, initial.seed: 2}
  - {name: plain-n25, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 25.0, fluid.number_density: 25.0,
     fluid.viscosity: 0.06377551020408163}
  - {name: plain-n30, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 30.0, fluid.number_density: 30.0,
     fluid.viscosity: 0.07653061224489796}
  - {name: plain-n30-seed2, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 30.0, fluid.number_density: 30.0,
     fluid.viscosity: 0.07653061224489796, initial.seed: 2}
  - {name: plain-n35, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 35.0, fluid.number_density: 35.0,
     fluid.viscosity: 0.08928571428571429}
  - {name: plain-n39.2, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 39.2, fluid.number_density: 39.2,
     fluid.viscosity: 0.1}
  - {name: plain-n39.2-seed2, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 39.2, fluid.number_density: 39.2,
     fluid.viscosity: 0.1, initial.seed: 2}
  # plain SPH, the paper's nu = 0.03/39.2
  - {name: plain-n20-paper-nu, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 20.0, fluid.number_density: 20.0,
     fluid.viscosity: 0.015306122448979591, stop.end_time: 2450}
  - {name: plain-n25-paper-nu, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 25.0, fluid.number_density: 25.0,
     fluid.viscosity: 0.019132653061224490, stop.end_time: 2450}
  - {name: plain-n39.2-paper-nu, fluid.cohesion: pairwise_spline, fluid.s_ff: 0.0, fluid.eos: linear, fluid.density: 39.2, fluid.number_density: 39.2,
     fluid.viscosity: 0.03, stop.end_time: 2450}
  # the long_range liquid (physics version 10's model at n = 39.2; K scaled as 1/n^2 below it)
  - {name: liquid-n39.2-paper-nu, fluid.number_density: 39.2, fluid.eos: van_der_waals, fluid.cohesion: long_range, fluid.far_attraction: 0.0022, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1, fluid.viscosity: 0.03, stop.end_time: 2450}
  - {name: liquid-n20, fluid.cohesion: long_range, fluid.eos: linear, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1, fluid.density: 20.0, fluid.number_density: 20.0, fluid.far_attraction: 0.008451,
     fluid.viscosity: 0.05102040816326531}
  - {name: liquid-n20-mu1-nu, fluid.cohesion: long_range, fluid.eos: linear, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1, fluid.density: 20.0, fluid.number_density: 20.0, fluid.far_attraction: 0.008451,
     fluid.viscosity: 0.5102040816326531, stop.end_time: 175}
  - {name: liquid-n20-paper-nu, fluid.cohesion: long_range, fluid.eos: linear, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1, fluid.density: 20.0, fluid.number_density: 20.0, fluid.far_attraction: 0.008451,
     fluid.viscosity: 0.015306122448979591, stop.end_time: 2450}
  - {name: liquid-n25-paper-nu, fluid.cohesion: long_range, fluid.eos: linear, fluid.far_repulsion: 10,
     fluid.far_repulsion_wall_weight: 1, fluid.density: 25.0, fluid.number_density: 25.0, fluid.far_attraction: 0.005409,
     fluid.viscosity: 0.019132653061224490, stop.end_time: 2450}
