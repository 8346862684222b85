study: s
scene: test_fast
grid:
  value: {from: 0, to: 1, count: 1000}
  radius: {from: 0.2, to: 3, count: 1000}
