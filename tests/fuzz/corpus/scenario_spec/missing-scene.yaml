mode: robot
world: {scene: no-such.yaml}
script: [train]
