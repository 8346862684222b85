scene: zero_gravity_droplet
stop:
  end_time: .inf
