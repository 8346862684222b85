# Issue 13: does an amorphous wall change the sliding speed, and its convergence in resolution?
# The lattice wall's drops slide 2.9-17x the paper's speed (reports/fig5-sliding-drops/), and
# their Ca/(Bo sin alpha) falls with the drop's resolution without levelling off (0.0225 at
# R = 1.5 h to 0.0156 at 4 h, reports/convergence-sliding-resolution/): the slip at the contact
# line is set by the discretisation, and the cubic wall lattice is the part of it the liquid does
# not choose. wall.jitter displaces every wall site by a seeded uniform amount within +-jitter
# spacings per axis (0.25 overlaps wall sites: density beyond the EOS at step 1, so the key stops
# at 0.2). This is convergence-sliding-resolution (Bo 1, alpha 60 deg, s_fs 0.03) over three walls.
# Measured at R = 2 h before this study (session 27, one run each): Ca 0.01875 on the lattice,
# 0.0133 at jitter 0.1, 0.0108 at 0.15 and 0.0098 at 0.2, the static angle 75.0, 75.5, 73.9, 73.8.
# 15 drops; the lattice's five took 760 s of job time on version 11.
#   fracsph run studies/wall-jitter-sliding.yaml -j 2 && fracsph report campaigns/wall-jitter-sliding
study: wall-jitter-sliding
scene: inclined_wall
bond: 1.0
inclination_deg: 60
wall: {s_fs: 0.03}
stop: {terminal_velocity_rel_tol: 0.02, end_time: 3000}
grid:
  wall.jitter: [0.0, 0.1, 0.2]
  droplet_radius_h: [1.5, 2, 2.5, 3, 4]
# One series per wall (the report's convergence section groups by the study's other axes).
convergence: {quantity: ca_over_bo_sin_alpha, axis: droplet_radius_h, finest: max}
