study: s
scene: test_fast
grid:
  radius: [0.5, "big"]
