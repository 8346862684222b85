study: s
scene: test_fast
series_points: 1.5
grid:
  value: [1]
