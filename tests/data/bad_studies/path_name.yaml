study: ../../etc
scene: test_fast
grid:
  value: [1, 2]
