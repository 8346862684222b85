study: s
scene: test_fast
grid:
  value: {from: 0, to: 1, step: -0.1}
