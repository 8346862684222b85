scene: 42
