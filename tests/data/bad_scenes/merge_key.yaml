scene: zero_gravity_droplet
base: &base
  s_ff: 0.05
fluid:
  <<: *base
