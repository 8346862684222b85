# Quick demo: 2 radii x 2 fluid strengths of the zero-gravity droplet (surface tension from
# Young-Laplace). A few minutes on 2 cores:  fracsph run studies/quick-demo.yaml -j 2
study: quick-demo
scene: zero_gravity_droplet
relax: {time: 40}
stop: {end_time: 120}
grid:
  droplet_radius_h: [1.5, 2.0]
  fluid.s_ff: [0.04, 0.05]
