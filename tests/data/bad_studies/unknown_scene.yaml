study: s
scene: no_such_scene
grid:
  value: [1]
