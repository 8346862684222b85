study: s
scene: test_fast
grid:
  radius: {from: 1, to: 1e300, count: 3}
