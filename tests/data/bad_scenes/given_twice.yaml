scene: zero_gravity_droplet
fluid.s_ff: 0.05
fluid:
  s_ff: 0.1
