timestep: 0.002
timestep: 0.001
seed: -1
