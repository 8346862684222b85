study: s
scene: test_fast
gird:
  value: [1, 2]
