scene: zero_gravity_droplet
fluid: &loop
  again: *loop
