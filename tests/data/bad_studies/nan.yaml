study: s
scene: test_fast
grid:
  value: [1, .nan]
