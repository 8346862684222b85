study: s
scene: test_fast
grid:
  valeu: [1, 2]
