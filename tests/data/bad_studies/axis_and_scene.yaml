study: s
scene: test_fast
value: 3
grid:
  value: [1]
