study: bad-guard
scene: zero_gravity_droplet
cases:
  - {name: a, expect: {status: ok, guard: density}}
