study: s
scene: test_fast
grid:
  value: [30, 30.000000000000004]
