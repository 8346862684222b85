# A drop of radius 3 h in zero gravity (paper Fig. 2): relaxed with set-up damping for 100 time
# units, then measured undamped; sigma = R P0 / 2 from the virial pressure.
scene: zero_gravity_droplet
droplet_radius_h: 3.0
fluid: { s_ff: 0.05, viscosity: 0.03 }
relax: { time: 100, damping: 0.1 }
stop: { end_time: 250 }
threads: 2
snapshots: { every: 500 }
