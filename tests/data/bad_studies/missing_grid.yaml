study: s
scene: test_fast
