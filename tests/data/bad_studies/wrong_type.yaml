study: s
scene: test_fast
grid:
  value: "many"
