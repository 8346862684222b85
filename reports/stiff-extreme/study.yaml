# Stiff and extreme cases, each with the verdict it must get (checked by the physics test
# StiffExtreme.EveryCaseGetsItsVerdict and shown in the report's Stability table):
#   fracsph run studies/stiff-extreme.yaml -j 2 && fracsph report campaigns/stiff-extreme
# Small drops (R = 1.5 h) and a short set-up keep it to minutes; every case is an inclined wall
# so that walls, gravity and the contact line are all exercised: gravity comes on at the latest
# settle.max_time = 150 after the set-up (settled or not) and is full from t = 250, so each drop
# slides for at least 150 time units (on physics version 4 with settle.max_time 600 and
# end_time 300 no drop got there).
study: stiff-extreme
scene: inclined_wall
droplet_radius_h: 1.5
bond: 1.0
inclination_deg: 45
fluid: {s_ff: 0.05, viscosity: 0.03}
wall: {s_fs: 0.03}
relax: {time: 60}
ramp: {s_fs_time: 40, gravity_time: 40}
settle: {max_time: 150}
stop: {end_time: 400, terminal_velocity_rel_tol: 0.02}
exclude: {require_steady: false}
cases:
  # Viscosity x300 and x1000: the viscous limit 0.5 rho dx^2 / mu governs dt above mu ~ 8.
  - {name: viscosity-10, fluid.viscosity: 10, expect: {status: ok, dt_limit: viscous}}
  - {name: viscosity-30, fluid.viscosity: 30, expect: {status: ok, dt_limit: viscous}}
  # A vertical wall, the paper's largest drop at Bo = 1 and Bo = 3 (tails are flagged in
  # film_fraction).
  - {name: vertical-bo1, inclination_deg: 90, bond: 1.0, expect: {status: ok}}
  - {name: vertical-bo3, inclination_deg: 90, bond: 3.0, expect: {status: ok}}
  # Super-hydrophobic (the drop may bounce or detach) and beyond s_ff (spreading to a film).
  - {name: superhydrophobic, wall.s_fs: 0.001, expect: {status: ok}}
  # (w = 1.74: s_fs 0.18 under physics version 10's map of s_fs to the wall weight, 0.1 before.)
  - {name: fully-wetting, wall.s_fs: 0.18, expect: {status: ok}}
  # Must be caught: the EOS exactly as printed (rho b / m > 1 at the liquid density), and a
  # fixed time step ten times the stable one of physics version 10 (~0.054 at 39.2 per h^3,
  # sound-speed limit; about 6 times version 11's ~0.09 at 20 per h^3, caught all the same). The version-3
  # liquid runs that step to the end without diverging, so the guard compares a fixed step with
  # the acoustic limit spacing/(c + |v|) (solver/stability.cpp).
  - {name: printed-eos, fluid.eos: van_der_waals_printed, expect: {status: unstable, guard: density}}
  - {name: dt-x10, time_step.fixed: 0.54, expect: {status: unstable}}
