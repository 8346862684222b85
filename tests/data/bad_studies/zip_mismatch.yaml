study: s
scene: test_fast
grid:
  zip:
    - {value: [1, 2, 3]}
    - {radius: [0.5, 0.6]}
