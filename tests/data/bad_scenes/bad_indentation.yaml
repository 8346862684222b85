scene: zero_gravity_droplet
fluid:
    s_ff: 0.05
  viscosity: 0.001
